// `./build.sh bench` runs this after `cargo bench --bench speed`: the standard 10-s turning run
// (propulsion 330 dyn, lateral force 100 dyn, axial shift 1 cm) through the browser's wasm build
// (dist/pkg) under Node, as the page runs it (`runProtocol`), and its ratio to the native median
// that the native benchmark wrote to target/bench/native_standard_run.json in the same
// `./build.sh bench`. Medians of repeated runs in one process.
//
//   node benches/wasm_speed.mjs [DIST] [NATIVE_JSON]

import { readFileSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { performance } from 'node:perf_hooks';

const dist = resolve(process.argv[2] ?? 'dist');
const nativeFile = resolve(process.argv[3] ?? 'target/bench/native_standard_run.json');
const pkg = await import(resolve(dist, 'pkg/quadturn.js'));
await pkg.default({ module_or_path: readFileSync(resolve(dist, 'pkg/quadturn_bg.wasm')) });

const params = { propulsion: 330, 'lateral-force': 100, 'axial-shift': 1 };
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

let outcome = pkg.runProtocol(params, 10); // warm the JIT
const times = [];
for (let i = 0; i < 41; i++) {
  const t0 = performance.now();
  outcome = pkg.runProtocol(params, 10);
  times.push((performance.now() - t0) / 1e3);
}
const wasm = median(times);
// The 10-s protocol and, from its warm-up, the straight baseline every turn is judged against.
const { warmup, ramp, settle, measure } = outcome.protocol;
const simulated = 2 * (warmup + ramp + settle + measure) - warmup;
const size = readFileSync(resolve(dist, 'pkg/quadturn_bg.wasm')).length;
console.log(`wasm (Node ${process.versions.node}): standard run median ${(wasm * 1e3).toFixed(3)} ms `
  + `(${(simulated / wasm).toFixed(0)}x real time, ${simulated.toFixed(2)} s simulated), curvature ${outcome.curvature.toFixed(6)}, wasm file ${(size / 1024).toFixed(0)} KB`);
if (existsSync(nativeFile)) {
  const native = JSON.parse(readFileSync(nativeFile, 'utf8'));
  const same = native.curvature === outcome.curvature ? 'the same curvature bit for bit' : `curvature differs: native ${native.curvature}`;
  // wasm runs the turn and its baseline one after the other on one thread; natively they run
  // side by side, so the like-for-like native figure is its CPU time (both threads).
  console.log(`native: standard run median ${(native.median_s * 1e3).toFixed(3)} ms wall, ${(native.cpu_s * 1e3).toFixed(3)} ms CPU; `
    + `wasm / native CPU = ${(wasm / native.cpu_s).toFixed(2)}, wasm / native wall = ${(wasm / native.median_s).toFixed(2)} (${same})`);
} else {
  console.log(`no native median at ${nativeFile}: run cargo bench --bench speed first`);
}
