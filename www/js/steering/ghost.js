// The ghost: a copy of the live model forked at one moment (Simulation.fork), then run side by
// side with its own controls or its own goal policy, drawn faded on the same canvas; or, for
// the Tour's comparisons, a model of other controls from the settled start, at the live
// model's time. It steps in the same loop as the model, so both see the same simulated time.

import { StateViews } from '../../pkg/views.js';
import { CONTROL_WORDS, rangesInWords } from '../controls/labels.js';
import { verdictText, fallWords } from '../play/measures.js';


export class Ghost {
  /**
   * @param {object} o Simulation (the wasm class), memory, layout, rows (the controls' table
   *   rows), policies; getSim() -> the live Simulation; steer (the SteerPanel, for the live
   *   goal); onChange() when the ghost appears or goes
   */
  constructor(root, o) {
    Object.assign(this, o);
    this.$ = (id) => root.querySelector(`#${id}`);
    this.sim = null;
    this.views = new StateViews(o.memory, o.layout);
    this.label = '';
    this.inputs = {};
    this.build();
    this.$('ghost-policy').append(new Option('Same as the model (keep its course)', ''));
    for (const p of this.policies) this.$('ghost-policy').append(new Option(p.name, p.id));
    this.$('ghost-start').addEventListener('click', () => this.start());
    this.$('ghost-remove').addEventListener('click', () => this.remove());
    this.$('ghost-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.apply();
    });
    this.showGoalChoice(false);
    this.show();
  }

  /** One number field per control, with the model's ranges (signed: negative turns right). */
  build() {
    const box = this.$('ghost-controls');
    for (const row of this.rows) {
      const id = `ghost-${row.name}`;
      const field = document.createElement('div');
      field.className = 'field';
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = `${CONTROL_WORDS[row.name]?.name ?? row.name} (${row.unit})`;
      const input = document.createElement('input');
      const edge = row.maxExclusive ? row.step : 0;
      Object.assign(input, {
        type: 'number', id, step: String(row.step), inputMode: 'decimal',
        min: String(row.min < 0 ? row.min + edge : row.min), max: String(row.max - edge),
      });
      field.append(label, input);
      box.append(field);
      this.inputs[row.name] = input;
    }
  }

  /** The policy choice only means something while the model follows a goal. */
  showGoalChoice(goal) {
    this.$('ghost-policy').disabled = !goal;
    this.$('ghost-policy-field').classList.toggle('inactive', !goal);
  }

  start() {
    this.remove();
    const main = this.getSim();
    const spec = this.steer.spec;
    const policy = spec ? this.$('ghost-policy').value : '';
    this.message('');
    try {
      if (policy && spec.course !== 'point') {
        // A course is laid out from the pose at the moment it is set: lay the model's out
        // again here, so that model and ghost start the same course from the same pose.
        main.setGoal(spec);
        this.steer.afterSet();
      }
      this.sim = main.fork();
      if (policy) this.sim.setGoal({ ...spec, policy });
    } catch (e) {
      this.message(`The ghost could not start: ${e.message ?? e}`);
      this.remove();
      return;
    }
    this.fill(main.readout().applied);
    const goal = policy || (spec && spec.policy);
    this.label = goal ? `ghost: ${this.steer.policyName(goal)}` : 'ghost';
    this.onChange();
    this.show();
  }

  /**
   * A ghost of these controls (by name; the others the live model's) from the settled start
   * (Simulation.settle), run to the live model's time or the live model run on to the ghost's,
   * so that both go on from one moment; `label` names it on the view.
   */
  startSettled(controls, label) {
    this.remove();
    const main = this.getSim();
    const params = main.params();
    this.sim = new this.Simulation({ ...params, controls: { ...params.controls, ...controls } });
    this.sim.settle(main.time());
    while (main.time() < this.sim.time() - 1e-9 && !main.failed()) main.advance(Math.min(1, this.sim.time() - main.time()));
    this.fill(this.sim.readout().applied);
    this.label = label;
    this.onChange();
    this.show();
  }

  /** The ghost's readout, or null without a ghost. */
  readout() {
    return this.sim ? this.sim.readout() : null;
  }

  fill(controls) {
    for (const row of this.rows) this.inputs[row.name].value = String(+controls[row.name].toFixed(3));
  }

  apply() {
    if (!this.sim) return;
    const c = {};
    for (const row of this.rows) {
      const text = this.inputs[row.name].value.trim();
      c[row.name] = text === '' ? NaN : Number(text);
      if (!Number.isFinite(c[row.name])) {
        this.message(`Ghost ${row.name}: "${text}" is not a number.`);
        return;
      }
    }
    try {
      this.sim.setControls(c);
      this.message('');
    } catch (e) {
      this.message(`Ghost: ${e.message ?? e}`);
    }
  }

  remove() {
    if (!this.sim) return;
    this.sim.free();
    this.sim = null;
    this.views = new StateViews(this.memory, this.layout);
    this.onChange();
    this.show();
  }

  /** No ghost, its policy back to the model's and its fields empty (Reset all). */
  clear() {
    this.remove();
    this.$('ghost-policy').value = '';
    this.$('ghost-form').reset();
    this.message('');
  }

  /** Run on with the live model (any number of seconds: a stride's Step can be several). */
  advance(seconds) {
    for (let left = seconds; this.sim && left > 1e-12; left -= 1) this.sim.advance(Math.min(1, left));
  }

  /** What the renderer needs to draw the ghost, or null. */
  scene() {
    if (!this.sim) return null;
    return { frame: this.views.frame(this.sim), trace: this.views.trace(this.sim), label: this.label };
  }

  message(text) {
    this.$('ghost-message').textContent = rangesInWords(text);
    this.$('ghost-message').hidden = !text;
  }

  /** The ghost's own readouts (a few times a second). */
  update() {
    this.showGoalChoice(Boolean(this.steer.spec));
    if (!this.sim) return;
    const r = this.sim.readout();
    const s = this.sim.steerStatus();
    // While its controller drives it, the ghost's fields would only fight it.
    const driven = Boolean(s);
    for (const input of Object.values(this.inputs)) input.disabled = driven;
    this.$('ghost-apply').disabled = driven;
    // A value that rounds to zero reads 0, not -0.000.
    const num = (x, d, unit) => (x === null || x === undefined ? '–' : `${(Math.abs(x) < 0.5 * 10 ** -d ? 0 : x).toFixed(d)} ${unit}`);
    const verdict = verdictText(r);
    let text = `running: t = ${r.t.toFixed(2)} s, speed ${num(r.speed, 2, 'cm/s')}, ${verdict.charAt(0).toLowerCase()}${verdict.slice(1)}`;
    if (s) {
      text += `, ${s.configurationName}, progress ${(100 * s.progress).toFixed(0)} %`;
      if (s.reached) text += `, goal reached in ${s.timeToGoal.toFixed(1)} s (path error ${s.pathErrorRms.toFixed(2)} cm RMS)`;
    }
    if (r.failure) text = `fell at t = ${r.failure.time.toFixed(2)} s: ${fallWords(r.failure)}`;
    this.status(text);
  }

  status(text) {
    const el = this.$('ghost-status');
    if (el.textContent !== text) el.textContent = text;
  }

  show() {
    const on = Boolean(this.sim);
    this.$('ghost-remove').disabled = !on;
    this.$('ghost-form').hidden = !on;
    this.$('ghost-start').textContent = on ? 'Start a new ghost here' : 'Start ghost here';
    if (!on) this.status('none');
  }
}
