// The ghost: a copy of the live model forked at one moment (Simulation.fork), then run side by
// side with its own controls or its own goal policy, drawn faded on the same canvas; or, for
// the Tour's comparisons, a model of other controls from the settled start, at the live
// model's time. It steps in the same loop as the model, so both see the same simulated time.

import { StateViews } from '../../pkg/views.js';
import { errorWords, fallWords } from '../controls/labels.js';
import { verdictText } from '../play/measures.js';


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
    this.$('ghost-policy').append(new Option(this.i18n.t('ghost.samePolicy'), ''));
    for (const p of this.policies) this.$('ghost-policy').append(new Option(this.steer.policyName(p.id), p.id));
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
      label.textContent = this.i18n.t('ghost.field', { name: this.i18n.t(`control.${row.name}.name`), unit: row.unit });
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
      this.message(this.i18n.t('ghost.failed', { why: errorWords(this.i18n, e.message ?? e) }));
      this.remove();
      return;
    }
    this.fill(main.readout().applied);
    const goal = policy || (spec && spec.policy);
    this.label = goal ? this.i18n.t('ghost.viewPolicy', { policy: this.steer.policyName(goal) }) : this.i18n.t('ghost.view');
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
        this.message(this.i18n.t('ghost.notNumber', { name: this.i18n.t(`control.${row.name}.name`), value: text }));
        return;
      }
    }
    try {
      this.sim.setControls(c);
      this.message('');
    } catch (e) {
      this.message(this.i18n.t('ghost.refused', { why: errorWords(this.i18n, e.message ?? e) }));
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
    this.$('ghost-message').textContent = text;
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
    const i18n = this.i18n;
    let text = i18n.t('ghost.running', { time: i18n.qty(r.t, 2, 's'), speed: i18n.qty(r.speed, 2, 'cm/s'), verdict: verdictText(i18n, r) });
    if (s) {
      const reached = s.reached
        ? i18n.t('ghost.reached', { time: i18n.qty(s.timeToGoal, 1, 's'), rms: i18n.qty(s.pathErrorRms, 2, 'cm') })
        : '';
      text = i18n.t('ghost.goal', { running: text, config: this.steer.configName(s), done: i18n.pct(s.progress), reached });
    }
    if (r.failure) text = i18n.t('ghost.fell', { time: i18n.qty(r.failure.time, 2, 's'), why: fallWords(i18n, r.failure) });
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
    this.$('ghost-start').textContent = this.i18n.t(on ? 'ghost.startNew' : 'ghost.start');
    if (!on) this.status(this.i18n.t('common.none'));
  }
}
