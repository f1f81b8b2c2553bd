// `./build.sh bench`: whole processes of the release CLI, as a user runs them. The median wall
// time of `quadturn run --duration 30 --json` on the standard turning controls (start-up, the
// run and the JSON output included), and one `quadturn figures` (Figs. 5-11 and the
// antagonistic figure, 40 x 40 heatmaps, on every core).
//
//   node benches/cli_speed.mjs [path/to/quadturn]

import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, availableParallelism } from 'node:os';
import { join, resolve } from 'node:path';
import { performance } from 'node:perf_hooks';

const bin = resolve(process.argv[2] ?? 'target/release/quadturn');
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function timed(args) {
  const t0 = performance.now();
  const r = spawnSync(bin, args, { encoding: 'utf8' });
  const s = (performance.now() - t0) / 1e3;
  if (r.status !== 0) throw new Error(`${bin} ${args.join(' ')} exited ${r.status}: ${r.stderr}`);
  return { s, out: r.stdout, err: r.stderr };
}

const run = ['run', '--propulsion', '330', '--lateral-force', '100', '--axial-shift', '1', '--duration', '30', '--json'];
// The 30-s protocol and, from its warm-up, the straight baseline the turn is judged against.
const { protocol } = JSON.parse(timed(run).out);
const simulated = 2 * (protocol.warmup + protocol.ramp + protocol.settle + protocol.measure) - protocol.warmup;
const times = Array.from({ length: 21 }, () => timed(run).s);
const t = median(times);
console.log(`quadturn run --duration 30 --json (standard controls): median ${(t * 1e3).toFixed(2)} ms per process, `
  + `${(30 / t).toFixed(0)}x the protocol's 30 s, ${(simulated / t).toFixed(0)}x real time for the ${simulated.toFixed(1)} s simulated with the baseline (21 processes)`);

const dir = mkdtempSync(join(tmpdir(), 'quadturn-bench-'));
try {
  const f = timed(['figures', '--out', dir]);
  const summary = f.err.trim().split('\n').pop();
  console.log(`quadturn figures: ${f.s.toFixed(1)} s wall on ${availableParallelism()} cores (${summary.replace(/^quadturn figures: wrote \S+ /, '')})`);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
