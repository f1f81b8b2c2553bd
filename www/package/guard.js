// Appended to wasm-bindgen's quadturn.js by www/package/finish.mjs: a Simulation used after
// free() (or after `using` disposed of it) says so, naming the method, instead of wasm-bindgen's
// "null pointer passed to rust"; free() a second time does nothing.
for (const name of Object.getOwnPropertyNames(Simulation.prototype)) {
    const d = Object.getOwnPropertyDescriptor(Simulation.prototype, name);
    if (name === 'constructor' || name.startsWith('__') || typeof d.value !== 'function') continue;
    const method = d.value;
    const freed = name === 'free'
        ? () => undefined
        : () => {
            throw new Error(`Simulation.${name}(): this Simulation was freed (free() was called on it); make a new one with new Simulation(params)`);
        };
    Object.defineProperty(Simulation.prototype, name, {
        ...d,
        value: {
            [name](...args) {
                return this.__wbg_ptr ? method.apply(this, args) : freed();
            },
        }[name],
    });
}
if (Symbol.dispose) Simulation.prototype[Symbol.dispose] = Simulation.prototype.free;
