// Every export of the JS package called, with what it returned, for the declarations' sync test:
// each returned value (and each input passed) becomes a TypeScript constant of the type the
// declarations give it, `const s3: ReturnType<Q.Simulation['readout']> = {...}`, and tsc
// --strict checks them. An object literal with a key the type does not declare is an error
// (excess property check), as is a missing key or a value of another type, so a field added in
// Rust fails until it is declared in src/wasm/types.d.ts.

/** A JS value as a TypeScript expression (typed arrays by their length: their content is data). */
export function literal(v) {
  if (v === undefined) return 'undefined';
  if (v === null) return 'null';
  if (typeof v === 'number') {
    if (Number.isNaN(v)) return 'NaN';
    if (!Number.isFinite(v)) return v > 0 ? 'Infinity' : '-Infinity';
    return Object.is(v, -0) ? '-0' : String(v);
  }
  if (typeof v === 'string' || typeof v === 'boolean') return JSON.stringify(v);
  if (ArrayBuffer.isView(v)) return `new ${v.constructor.name}(${v.length})`;
  if (Array.isArray(v)) return `[${v.map(literal).join(', ')}]`;
  if (typeof v === 'object') return `{${Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${literal(x)}`).join(', ')}}`;
  throw new Error(`cannot write a ${typeof v} as a literal`);
}

/**
 * Call every export of the package `Q` (its module namespace) and `views` (quadturn/views),
 * after `init`. Returns { samples: [{type, value}], called: Set of export and method names }.
 */
export function collect(Q, views, memory) {
  const samples = [];
  const called = new Set();
  const out = (type, value) => {
    // A Simulation (fork's) is typed by wasm-bindgen's own class declaration, not by a literal.
    if (!(value instanceof Q.Simulation)) samples.push({ type, value });
    return value;
  };
  // A free function: its result as its declared return type, its arguments as its parameters.
  const fn = (name, ...args) => {
    called.add(name);
    args.forEach((a, i) => {
      if (a !== null && typeof a === 'object') out(`Parameters<typeof Q.${name}>[${i}]`, a);
    });
    return out(`ReturnType<typeof Q.${name}>`, Q[name](...args));
  };
  // A method of Simulation, likewise.
  const method = (sim, name, ...args) => {
    called.add(`Simulation.${name}`);
    args.forEach((a, i) => {
      if (a !== null && typeof a === 'object') out(`Parameters<Q.Simulation['${name}']>[${i}]`, a);
    });
    return out(`ReturnType<Q.Simulation['${name}']>`, sim[name](...args));
  };

  // What init() runs (it routes Rust panics to the console): calling it again changes nothing.
  fn('start');
  // The tables.
  for (const name of ['parameterTable', 'controlTable', 'presets', 'frameLayout', 'strategies', 'courses', 'policies', 'configurations', 'exampleSchedules', 'pushLimit', 'bodies']) fn(name);
  fn('checkControl', 'bending', 0.3);
  fn('parseControl', 'lateral-force', ' 120 ');
  fn('heatmapColour', 'sequential', 0.5);
  fn('heatmapColour', 'diverging', -0.5);

  // Whole runs: a turn, and a fall (bent too far at high speed: it falls as the bend settles).
  fn('runProtocol', { propulsion: 330, 'lateral-force': 100, 'axial-shift': 1 }, 4);
  const fell = fn('runProtocol', { body: { mass: 25 }, controls: { propulsion: 1300, bending: 1.5, 'axial-shift': 1 }, variant: { bendingFrame: 'segment' } });
  if (fell.stable) throw new Error('the falling run did not fall: the sample has no failure');
  const single = { kind: 'bending', n: 2, axialShift: 1 };
  const pair = { kind: 'bending+lateral-force', n: 2, axialShift: 1, s: 0.5 };
  fn('panelPlan', single);
  fn('panelPlan', pair);
  fn('panelPlan', { ...single, mass: 4000, axialShift: 3 });
  const column = fn('panelColumn', single, 0);
  fn('panelCsv', single, column.map((c) => c.row));

  // A simulation, from its constructor on: the state at the start (nothing measured yet), then
  // walking, steering to a goal, following a schedule, pushed until it falls.
  called.add('Simulation.constructor');
  const input = { propulsion: 330, 'axial-shift': 1 };
  out('ConstructorParameters<typeof Q.Simulation>[0]', input);
  const sim = new Q.Simulation(input);
  method(sim, 'readout');
  method(sim, 'coursePath');
  method(sim, 'steerStatus');
  method(sim, 'scheduleStatus');
  method(sim, 'setControl', 'lateral-force', 80);
  method(sim, 'setControls', { bending: 0.1, 'lateral-shift': 0 });
  method(sim, 'advance', 1);
  method(sim, 'advance', 1);
  method(sim, 'step');
  method(sim, 'advanceStride');
  // The settled start: the readout then has its verdict (and a steady turn its curvature).
  const settled = new Q.Simulation({ propulsion: 330, 'lateral-force': 150, 'axial-shift': 1 });
  method(settled, 'settle');
  method(settled, 'readout');
  method(settled, 'settle', 30);
  settled.free();
  for (const name of ['time', 'dt', 'failed', 'framePtr', 'frameLen', 'tracePtr', 'traceHead', 'traceCount', 'traceTagPtr', 'params', 'readout']) method(sim, name);
  method(sim, 'footfalls', 0);
  const v = new views.StateViews(memory, Q.frameLayout());
  called.add('views.StateViews');
  out('Float64Array', v.frame(sim));
  const trace = out('import("quadturn/views").TraceView', v.trace(sim));
  called.add('views.tracePoints');
  out('ReturnType<typeof import("quadturn/views").tracePoints>', views.tracePoints(trace).slice(0, 3));

  method(sim, 'setGoal', { course: 'corner', policy: 'paper' });
  method(sim, 'advance', 1);
  method(sim, 'coursePath');
  method(sim, 'steerStatus');
  method(sim, 'readout');
  method(sim, 'setGoal', { course: 'point', x: 30, y: 10, policy: 'best', cruise: 400, adaptSpeed: true });
  method(sim, 'setGoal', { course: 'circle', radius: 15, policy: 'fixed:lateral-force' });
  method(sim, 'clearGoal');
  const example = Q.exampleSchedules()[0];
  method(sim, 'setSchedule', example.schedule);
  method(sim, 'setSchedule', { steps: [{ t: 0.2, set: { bending: 0.2 }, ramp: 0.1 }, { touchdown: 'LF', count: 2, phase: 0.5, set: { 'lateral-force': 50 } }] });
  method(sim, 'advance', 1);
  method(sim, 'scheduleStatus');
  method(sim, 'clearSchedule');
  const ghost = method(sim, 'fork');
  method(ghost, 'push', 0, Q.pushLimit());
  method(ghost, 'advance', 1);
  method(ghost, 'readout');
  method(ghost, 'reset');
  called.add('Simulation.free');
  ghost.free();
  sim.free();
  return { samples, called };
}

/** The TypeScript file of the samples. */
export function samplesFile(samples) {
  const lines = [
    '// Written by tests/types/package.test.mjs: what the package returned, typed as its declarations say.',
    "import * as Q from 'quadturn';",
    '',
  ];
  samples.forEach(({ type, value }, i) => lines.push(`export const s${i}: ${type} = ${literal(value)};`));
  return lines.join('\n') + '\n';
}
