// What the page claims, against a run of the model, with no browser: the wasm of dist/pkg under
// Node, the Tour's steps and the figures' shared colour scale as dist/ has them.
//
//   node --test tests/e2e/claims.test.mjs      (QUADTURN_DIST: a built dist/, default <repo>/dist)
//
// Each of the Tour's comparisons is run as the page runs it after "Show me": the model from its
// settled start (Simulation.settle), the ghost from its own at the same moment, both 2 s on. The
// claim must hold there as the Tour words it, and each rival must be fair: the sharpest steady
// turn its strategy makes on its slider's steps at that leg force and axial shift (by the
// figures' protocol). When the model changes, a failure here names the step that is stale.
// The page ships the full sweep's verdicts (docs/claims/claims.json, `quadturn claims`) as
// dist/data/claims.json, and each step that states a claim names the statements it stands for.

import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '../..');
const DIST = path.resolve(process.env.QUADTURN_DIST || path.join(ROOT, 'dist'));
const load = (file) => import(pathToFileURL(path.join(DIST, file)).href);

let Q;
let STEPS;
let tour;
let PRESETS;
let ROWS;

before(async () => {
  assert.ok(fs.existsSync(path.join(DIST, 'pkg/quadturn_bg.wasm')), `no wasm in ${DIST}: build the page first (./build.sh)`);
  Q = await load('pkg/quadturn.js');
  await Q.default({ module_or_path: fs.readFileSync(path.join(DIST, 'pkg/quadturn_bg.wasm')) });
  ({ STEPS } = await load('js/tour/steps.js'));
  tour = await load('js/tour/tour.js');
  PRESETS = Q.presets();
  ROWS = Q.controlTable();
});

const preset = (id) => PRESETS.find((p) => p.id === id);

/** The model and a ghost as the page shows them after "Show me": both settled, at one moment,
 * then `seconds` on; their readouts. */
function shown(model, ghost, seconds = 2) {
  const m = new Q.Simulation(model);
  const g = ghost && new Q.Simulation(ghost);
  try {
    m.settle();
    if (g) {
      g.settle(m.time());
      while (m.time() < g.time() - 1e-9) m.advance(Math.min(1, g.time() - m.time()));
    }
    for (let left = seconds; left > 1e-9; left -= 0.5) {
      m.advance(Math.min(0.5, left));
      g?.advance(Math.min(0.5, left));
    }
    return { model: m.readout(), ghost: g ? g.readout() : null, time: m.time() };
  } finally {
    m.free();
    g?.free();
  }
}

/** The steady curvature of a run of the protocol (the figures'), or null. */
function steady(controls) {
  const o = Q.runProtocol(controls);
  return o.steady ? o.curvature : null;
}

/** The values a control's slider takes toward the turn: 0, step, ..., its largest. */
function steps(name) {
  const row = ROWS.find((r) => r.name === name);
  const max = row.maxExclusive ? row.max - row.step : row.max;
  const n = Math.round(max / row.step);
  return Array.from({ length: n + 1 }, (_, k) => Number((k * row.step).toFixed(6)));
}

/** The sharpest steady turn of `name` alone over its slider's steps, the other controls as in
 * `controls`: {value, curvature}. */
function sharpest(controls, name) {
  let best = { value: 0, curvature: -Infinity };
  for (const v of steps(name)) {
    const k = steady({ ...controls, [name]: v });
    if (k !== null && k > best.curvature) best = { value: v, curvature: k };
  }
  return best;
}

test('T1. every step of the Tour names a preset the model has, and each comparison\'s rival keeps the leg force and axial shift', () => {
  assert.ok(STEPS.length >= 6, `${STEPS.length} steps`);
  for (const s of STEPS) {
    const id = s.preset ?? s.predict?.from;
    assert.ok(preset(id), `step ${s.id}: preset ${id}`);
    if (s.rival) {
      for (const shared of ['propulsion', 'axial-shift']) assert.ok(!(shared in s.rival.controls), `step ${s.id}: the rival sets ${shared}`);
    }
  }
  assert.ok(STEPS.at(-1).predict, 'the last step asks for a prediction');
});

test('T2. each comparative claim holds as the page shows it, within 2 s of "Show me", and the page words it so', () => {
  const seen = [];
  for (const s of STEPS.filter((x) => x.preset)) {
    const model = preset(s.preset).controls;
    const ghost = s.rival ? { ...model, ...s.rival.controls } : null;
    const { model: m, ghost: g, time } = shown(model, ghost);
    const c = tour.comparison(m, g);
    if (!g) {
      assert.equal(m.state, 'straight', `step ${s.id}: ${JSON.stringify(m)}`);
      assert.equal(c.key, 'straight');
      seen.push(`${s.id}: straight at t = ${time.toFixed(1)} s`);
      continue;
    }
    assert.equal(m.state, 'turning', `step ${s.id}: the model is in a steady turn 2 s after Show me: ${JSON.stringify(m)}`);
    assert.equal(g.state, 'turning', `step ${s.id}: the ghost (${JSON.stringify(s.rival.controls)}) is in a steady turn: ${JSON.stringify(g)}`);
    const ratio = m.curvature / g.curvature;
    assert.ok(ratio > 1.1, `step ${s.id}: the claim is that the model turns sharper: ${m.curvature} against the ghost's ${g.curvature} /cm`);
    assert.equal(c.key, 'sharper', `step ${s.id}: ${c.text}`);
    // The live measures are the figures': within 2 % of the protocol's steady curvature.
    for (const [who, r, controls] of [['model', m, model], ['ghost', g, ghost]]) {
      const k = steady(controls);
      assert.ok(k !== null && Math.abs(r.curvature - k) <= 0.02 * Math.abs(k), `step ${s.id}: the ${who}'s ${r.curvature} /cm live, ${k} by the protocol`);
    }
    seen.push(`${s.id}: ${m.curvature.toFixed(4)} against ${g.curvature.toFixed(4)} /cm (${ratio.toFixed(2)}x) at t = ${time.toFixed(1)} s`);
  }
  console.log(`tour comparisons: ${seen.join('; ')}`);
});

test('T3. each rival is fair: its strategy\'s sharpest steady turn on its slider\'s steps at that leg force and axial shift (and a step more tips it over where the Tour says so)', () => {
  const seen = [];
  for (const s of STEPS.filter((x) => x.rival)) {
    const model = preset(s.preset).controls;
    const ghost = { ...model, ...s.rival.controls };
    const name = s.rival.strategy;
    if (name === null) {
      // The same controls less one strategy: the model's own, with that one off.
      const off = Object.entries(s.rival.controls);
      assert.ok(off.length === 1 && off[0][1] === 0, `step ${s.id}: the rival switches one strategy off: ${JSON.stringify(s.rival.controls)}`);
      // "Sharper than either alone" (Fig. 9A): no bend alone on the bending slider's steps, and
      // no lateral force alone on its, turns as sharply as the pair at this leg force.
      const pair = steady(model);
      const bend = sharpest({ ...model, 'lateral-force': 0 }, 'bending');
      const push = sharpest({ ...model, bending: 0 }, 'lateral-force');
      assert.ok(pair > 1.1 * bend.curvature && pair > 1.1 * push.curvature, `step ${s.id}: the pair's ${pair} /cm against the sharpest bend alone (${bend.value} rad, ${bend.curvature}) and lateral force alone (${push.value} dyn, ${push.curvature})`);
      seen.push(`${s.id}: the pair ${pair.toFixed(4)} /cm; the sharpest bend alone ${bend.value} rad, ${bend.curvature.toFixed(4)}; lateral force alone ${push.value} dyn, ${push.curvature.toFixed(4)}`);
      continue;
    }
    const others = Object.fromEntries(['bending', 'lateral-force', 'lateral-shift'].map((n) => [n, n === name ? 0 : ghost[n]]));
    assert.ok(Object.values(others).every((v) => v === 0), `step ${s.id}: the rival turns with ${name} alone: ${JSON.stringify(ghost)}`);
    const best = sharpest({ ...ghost, ...others }, name);
    assert.equal(ghost[name], best.value, `step ${s.id}: the rival's ${name} ${ghost[name]} is not its sharpest steady turn at ${ghost.propulsion} dyn: ${best.value} turns at ${best.curvature} /cm`);
    if (s.rival.tipsOver) {
      const step = ROWS.find((r) => r.name === name).step;
      const next = Q.runProtocol({ ...ghost, [name]: Number((ghost[name] + step).toFixed(6)) });
      assert.equal(next.stable, false, `step ${s.id}: one step more of ${name} than the rival's tips it over`);
    }
    seen.push(`${s.id}: ${name} ${best.value} is the sharpest steady, ${best.curvature.toFixed(4)} /cm`);
  }
  console.log(`tour rivals: ${seen.join('; ')}`);
});

test('T4. the prediction step\'s set-up does one of the things it offers, run from its start as the page runs it', () => {
  const s = STEPS.at(-1);
  const controls = { ...preset(s.predict.from).controls, ...s.predict.set };
  const low = shown(preset(s.predict.from).controls, null, 0).model;
  const sim = new Q.Simulation(controls);
  let r;
  try {
    for (let t = 0; t < 120 && !sim.failed(); t++) {
      sim.advance(1);
      r = sim.readout();
      if (tour.outcome(r, low)) break;
    }
    r = sim.readout();
  } finally {
    sim.free();
  }
  const got = tour.outcome(r, low);
  assert.ok(s.predict.options.some((o) => o.id === got), `the set-up ${JSON.stringify(controls)} did none of the options: ${JSON.stringify(r)}`);
  console.log(`tour prediction: ${JSON.stringify(controls)} -> ${got}${r.failure ? ` at ${r.failure.time.toFixed(1)} s` : ''}`);
});

test('T5. the figures\' shared colour scale holds every steady turn of the regenerated figures', async () => {
  const { SHARED_SCALE } = await load('js/figures/heatmap.js');
  const file = path.join(ROOT, 'docs/figures/maxima.csv');
  // The identity line (# quadturn-figures ...) comes before the header.
  const [header, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n').filter((l) => !l.startsWith('#')).map((l) => l.split(','));
  const cols = ['grid_curvature', 'grid_settled', 'curvature', 'settled_curvature'].map((c) => header.indexOf(c));
  const top = Math.max(...rows.flatMap((r) => cols.map((i) => Math.abs(Number(r[i]))).filter(Number.isFinite)));
  assert.ok(cols.every((i) => i >= 0) && rows.length > 0 && Number.isFinite(top) && top > 0, `maxima.csv read: columns ${cols}, ${rows.length} rows, top ${top}`);
  const scale = SHARED_SCALE / Q.parameterTable().find((r) => r.name === 'length').default;
  assert.ok(top <= scale, `the sharpest steady turn of docs/figures/maxima.csv, ${top} /cm, is beyond the shared scale's ${scale} /cm (heatmap.js SHARED_SCALE)`);
  console.log(`figures scale: 0 to ${scale} /cm shared; the sharpest steady turn in maxima.csv ${top.toFixed(4)} /cm`);
});

test('T6. the page ships the full sweep\'s verdicts byte for byte, every statement a step names is in them, and a step reads the weakest verdict of its statements', async () => {
  const shipped = path.join(DIST, 'data/claims.json');
  assert.ok(fs.existsSync(shipped), `${shipped}: the web build copies docs/claims/claims.json there`);
  const source = fs.readFileSync(path.join(ROOT, 'docs/claims/claims.json'));
  assert.ok(fs.readFileSync(shipped).equals(source), `${shipped} is not byte for byte docs/claims/claims.json`);
  const { readClaims, sweepVerdict, VERDICTS } = await load('js/tour/claims.js');
  const json = JSON.parse(source.toString('utf8'));
  const claims = readClaims(json);
  assert.equal(claims.size, json.claims.length, `every statement of the file has an id and a verdict among ${VERDICTS.join(', ')}`);
  const seen = [];
  for (const s of STEPS) {
    if (s.predict) {
      assert.equal(s.claims, undefined, 'the prediction step states no claim of the paper');
      continue;
    }
    assert.ok(Array.isArray(s.claims) && s.claims.length, `step ${s.id} states a claim and names no statement of quadturn claims`);
    for (const id of s.claims) assert.ok(claims.has(id), `step ${s.id}: no statement "${id}" in docs/claims/claims.json (${[...claims.keys()].join(', ')})`);
    const found = sweepVerdict(claims, s.claims);
    assert.equal(found.verdict, json.claims.find((c) => c.id === s.claims[0]).verdict);
    seen.push(`${s.id}: ${s.claims.join(', ')} ${found.verdict}`);
  }
  // The verdict of several statements is the weakest; a missing one, or no file, gives none.
  const some = readClaims({ claims: [{ id: 'a', verdict: 'holds' }, { id: 'b', verdict: 'partly' }, { id: 'c', verdict: 'fails' }, { id: 'd', verdict: 'maybe' }, { verdict: 'holds' }] });
  assert.deepEqual([...some.keys()], ['a', 'b', 'c'], 'statements without an id or a known verdict are left out');
  assert.equal(sweepVerdict(some, ['a', 'b']).verdict, 'partly');
  assert.equal(sweepVerdict(some, ['a', 'c', 'b']).verdict, 'fails');
  assert.equal(sweepVerdict(some, ['a']).verdict, 'holds');
  assert.equal(sweepVerdict(some, ['a', 'd']), null);
  assert.equal(sweepVerdict(some, []), null);
  assert.equal(sweepVerdict(null, ['a']), null);
  assert.equal(readClaims(null).size, 0);
  assert.equal(readClaims({ claims: 'no' }).size, 0);
  console.log(`tour statements: ${seen.join('; ')}`);
});
