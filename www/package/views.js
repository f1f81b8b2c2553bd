// Zero-copy views of a Simulation's state: Float64Array and Uint8Array views straight over the
// wasm module's memory, for drawing at 60 frames a second without copying or allocating.
//
// A view over wasm memory goes stale in two ways: when the memory grows (any call into the
// model may allocate; the old ArrayBuffer is then detached and every view on it reads as
// empty), and when a simulation's buffers move (after reset(), which rebuilds them). StateViews
// re-creates its views whenever either has happened, so its views are always safe to read right
// after the call that returns them. Keep one StateViews per simulation, and do not keep a view
// across another call into the model: ask for it again.

export class StateViews {
  /**
   * @param {WebAssembly.Memory} memory the module's memory (`(await init()).memory`)
   * @param {import('./quadturn.js').FrameLayout} layout `frameLayout()`
   */
  constructor(memory, layout) {
    this.memory = memory;
    this.layout = layout;
    this.frameView = null;
    this.traceView = null;
    this.tagView = null;
  }

  view(Type, current, ptr, length) {
    if (!current || current.buffer !== this.memory.buffer || current.byteOffset !== ptr || current.length !== length) {
      return new Type(this.memory.buffer, ptr, length);
    }
    return current;
  }

  /** The simulation's frame buffer, refreshed now: `layout.length` values at the layout's
   * offsets (positions in cm, angles in rad, forces in dyn). */
  frame(sim) {
    const ptr = sim.framePtr();
    this.frameView = this.view(Float64Array, this.frameView, ptr, sim.frameLen());
    return this.frameView;
  }

  /** The COM trace: a ring of `capacity` (x, y) points (cm), `count` of them written, the next
   * to be written (the oldest, once full) at `head`; and the parallel ring of configuration tags
   * (what a goal's pilot was turning with at each point, `configurations()`). */
  trace(sim) {
    const n = this.layout.tracePoints;
    this.traceView = this.view(Float64Array, this.traceView, sim.tracePtr(), 2 * n);
    this.tagView = this.view(Uint8Array, this.tagView, sim.traceTagPtr(), n);
    return { points: this.traceView, tags: this.tagView, head: sim.traceHead(), count: sim.traceCount(), capacity: n };
  }
}

/** The trace's points in the order they were walked, oldest first, as [x, y] pairs (cm): a
 * copy, for when a few are needed (drawing reads the ring in place). */
export function tracePoints(trace) {
  const out = [];
  const start = trace.count < trace.capacity ? 0 : trace.head;
  for (let k = 0; k < trace.count; k++) {
    const i = (start + k) % trace.capacity;
    out.push([trace.points[2 * i], trace.points[2 * i + 1]]);
  }
  return out;
}
