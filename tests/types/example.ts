// A typed example of the JS API and the <quadturn-sim> element, as a web author would write it.
// Type-checked with tsc --strict (tests/types/package.test.mjs); not run. Every value here is
// typed by the declarations alone: no annotations are needed, and a wrong name fails.

import init, {
  Simulation, runProtocol, controlTable, parameterTable, parseControl, checkControl, presets,
  frameLayout, courses, policies, panelPlan, panelColumn, panelCsv, heatmapColour,
  type Controls, type ControlName, type Outcome, type Readout, type Goal, type Schedule,
} from 'quadturn';
import { StateViews, tracePoints } from 'quadturn/views';
import type { QuadturnSim, QuadturnInvalid } from './site/quadturn-sim.js';

export async function walkAndTurn(wasm: ArrayBuffer): Promise<string> {
  const { memory } = await init({ module_or_path: wasm });

  // The table: names, units and ranges of every control.
  const rows = controlTable();
  const defaults = {} as Controls;
  for (const r of rows) defaults[r.name] = r.default;
  const names: ControlName[] = rows.map((r) => r.name);
  const bending = parameterTable().find((r) => r.name === 'bending');
  const range = bending ? `${bending.min} to ${bending.max} ${bending.unit}` : '';

  // One run of the paper's protocol.
  const o: Outcome = runProtocol({ propulsion: 330, 'lateral-force': 100, 'axial-shift': 1 });
  const radius = o.stable && o.curvature !== null ? 1 / o.curvature : Infinity;
  const lf: number | null = o.dutyFactors.LF;

  // A live simulation, steered while it runs, read through zero-copy views.
  const sim = new Simulation({ ...defaults, propulsion: 500 });
  sim.setControl('bending', parseControl('bending', '0.3'));
  sim.setControls({ 'lateral-force': 50, 'axial-shift': 1 });
  checkControl('lateral-shift', 0.5);
  const layout = frameLayout();
  const views = new StateViews(memory, layout);
  let last: Readout = sim.readout();
  for (let k = 0; k < 50 && !sim.failed(); k++) {
    sim.advance(0.1);
    last = sim.readout();
  }
  const frame: Float64Array = views.frame(sim);
  const heading = frame[layout.yaw];
  const path: [number, number][] = tracePoints(views.trace(sim));
  const touchdowns = sim.footfalls(0).filter((e) => e.touchdown && e.limb === 'LF').length;
  const target: number = last.target['lateral-force'];

  // A goal, then a schedule.
  const course = courses().find((c) => c.id === 'circle');
  const goal: Goal = { course: 'circle', radius: course?.radius ?? 20, policy: policies()[0].id };
  sim.setGoal(goal);
  sim.advance(1);
  const status = sim.steerStatus();
  const progress = status ? status.progress : 0;
  const points = sim.coursePath()?.points.length ?? 0;
  sim.clearGoal();
  const schedule: Schedule = { steps: [{ t: 1, set: { bending: 0 } }, { touchdown: 'RF', count: 3, set: { propulsion: 400 }, ramp: 0.5 }] };
  sim.setSchedule(schedule);
  sim.advance(1);
  const applied = sim.scheduleStatus()?.applied.map((a) => `${a.trigger} at ${a.at} s`) ?? [];
  const ghost = sim.fork();
  ghost.push(0, 200);
  ghost.free();
  sim.free();

  // A heatmap panel, a column at a time, and its CSV.
  const request = { kind: 'lateral-force', n: 4, axialShift: 1 };
  const plan = panelPlan(request);
  const cells = plan.propulsion.flatMap((_, col) => panelColumn(request, col));
  const csv: string = panelCsv(request, cells.map((c) => c.row));
  const colour = heatmapColour('sequential', cells.filter((c) => c.stable).length / cells.length);
  const fastest = presets().reduce((a, p) => (p.controls.propulsion > a.controls.propulsion ? p : a));

  return [names.join(','), range, radius, lf, heading, path.length, touchdowns, target, progress, points, applied.join(';'), csv.length, colour, fastest.id, last.stage].join(' ');
}

// The element: typed from its tag name, its events with their details.
export function companion(): void {
  const sim: QuadturnSim | null = document.querySelector('quadturn-sim');
  if (!sim) return;
  sim.setAttribute('bending', '0.4');
  sim.addEventListener('quadturn-readout', (e) => {
    const speed: number | null = e.detail.speed;
    document.title = `${speed ?? '–'} cm/s`;
  });
  sim.addEventListener('quadturn-invalid', (e: CustomEvent<QuadturnInvalid>) => {
    console.warn(e.detail.attribute, e.detail.value, e.detail.message);
  });
  sim.ready.then(() => {
    const s = sim.simulation;
    if (s) s.setControl('propulsion', 200);
    sim.pause();
    sim.play();
    sim.reset();
    const r = sim.readout;
    if (r && r.curvature !== null) console.log(r.curvature, sim.playing);
  });
  const made = document.createElement('quadturn-sim');
  made.setAttribute('controls', 'bending,propulsion');
  document.body.append(made);
  made.remove();
}
