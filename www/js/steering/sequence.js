// Sequenced commands: a schedule of control changes, each triggered at a time or at a limb's
// n-th touchdown (Simulation.setSchedule), edited as JSON, run from a reset, and followed as
// its steps are applied. The schedule's timing is the model's; this module asks and shows.

import { errorWords } from '../controls/labels.js';

/** A step's settings: the controls by their names in the schedule (as the JSON has them), each
 * with its value the locale's way. */
function setText(i18n, set) {
  return i18n.list(Object.entries(set ?? {}).map(([k, v]) => i18n.t('seq.setting', { name: k, value: typeof v === 'number' ? i18n.num(v, 6, { trim: true }) : String(v) })));
}

/** An example's name or description (seq.ID.name, seq.ID.description), the model's own where
 * the tables lack it. */
function exampleWords(i18n, x, part) {
  const key = `seq.${x.id}.${part}`;
  return i18n.has(key) ? i18n.t(key) : x[part];
}

export class SequencePanel {
  /**
   * @param {object} o examples (exampleSchedules()); getSim(); restart() resets the model (no
   *   goal); load(controls) sets the sliders and the model's targets (names as the sliders');
   *   onStart() before a schedule is set (to stop a goal); onActive(bool)
   */
  constructor(root, o) {
    Object.assign(this, o);
    this.$ = (id) => root.querySelector(`#${id}`);
    this.schedule = null; // the schedule running, as parsed
    this.shown = 0; // applied steps already listed
    const i18n = this.i18n;
    for (const x of this.examples) this.$('seq-example').append(new Option(exampleWords(i18n, x, 'name'), x.id));
    this.$('seq-example').addEventListener('change', () => this.pick());
    this.$('seq-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.run();
    });
    this.$('seq-stop').addEventListener('click', () => this.stop());
    this.pick();
    this.state(i18n.t('common.none'));
  }

  pick() {
    const x = this.examples.find((e) => e.id === this.$('seq-example').value);
    if (!x) return;
    const i18n = this.i18n;
    this.$('seq-description').textContent = exampleWords(i18n, x, 'description');
    this.$('seq-json').value = JSON.stringify(x.schedule, null, 2);
    const c = x.start;
    this.$('seq-use-start-text').textContent = i18n.t('seq.useStart', {
      propulsion: i18n.qty(c.propulsion, 0, 'dyn'), axialShift: i18n.qty(c['axial-shift'], 2, 'cm', { trim: true }),
      turn: c.bending || c['lateral-force'] || c['lateral-shift'] ? 'yes' : 'no',
    });
    this.error('');
  }

  /** The example's starting controls, under the sliders' names. */
  startControls() {
    return { ...this.examples.find((e) => e.id === this.$('seq-example').value).start };
  }

  /** Parse the text, check it on a throwaway copy of the model, then reset and run it. */
  run() {
    let schedule;
    try {
      schedule = JSON.parse(this.$('seq-json').value);
    } catch (e) {
      this.error(this.i18n.t('seq.json.invalid', { why: e.message }));
      return;
    }
    const probe = this.getSim().fork();
    try {
      probe.setSchedule(schedule); // the error names the step and the field
    } catch (e) {
      this.error(errorWords(this.i18n, e.message ?? e));
      return;
    } finally {
      probe.free();
    }
    this.onStart();
    // An example's description is of a run from its own start (e.g. walking fast first).
    if (this.$('seq-use-start').checked) this.load(this.startControls());
    this.restart();
    this.getSim().setSchedule(schedule);
    this.afterSet(schedule);
    this.onActive(true);
  }

  afterSet(schedule) {
    this.schedule = schedule;
    this.shown = 0;
    this.$('seq-applied').replaceChildren();
    this.$('seq-stop').disabled = false;
    this.error('');
    this.state(this.i18n.t('seq.state', { why: 'running', applied: 0, steps: schedule.steps.length }));
  }

  stop() {
    if (!this.schedule) return;
    this.getSim().clearSchedule();
    this.ended('stopped');
    this.onActive(false);
  }

  /** Stopped, the first example picked again, nothing listed (Reset all). */
  resetForm() {
    this.stop();
    this.$('seq-example').value = this.examples[0]?.id ?? '';
    this.$('seq-use-start').checked = true;
    this.pick();
    this.$('seq-applied').replaceChildren();
    this.state(this.i18n.t('common.none'));
  }

  /** The model has dropped the schedule for a goal: forget it here too. */
  dropped() {
    if (this.schedule) this.ended('replaced');
  }

  /** @param why stopped, replaced (by a goal) or done */
  ended(why) {
    const n = this.schedule.steps.length;
    this.state(this.i18n.t('seq.state', { why, applied: this.shown, steps: n }));
    this.schedule = null;
    this.$('seq-stop').disabled = true;
  }

  error(text) {
    this.$('seq-error').textContent = text;
    this.$('seq-error').hidden = !text;
  }

  state(text) {
    const el = this.$('seq-status');
    if (el.textContent !== text) el.textContent = text;
  }

  /** The state shown on the view while a schedule runs. */
  stateText(r) {
    if (!this.schedule || r.failure) return null;
    return this.i18n.t('seq.view', { applied: this.shown, steps: this.schedule.steps.length });
  }

  /** List the steps applied since the last look (a few times a second). */
  update() {
    if (!this.schedule) return;
    const s = this.getSim().scheduleStatus();
    if (!s) return;
    const list = this.$('seq-applied');
    for (const a of s.applied.slice(this.shown)) {
      const li = document.createElement('li');
      const step = this.schedule.steps[a.index];
      // A touchdown trigger's time is only known when it happens: show it beside the application.
      const i18n = this.i18n;
      li.textContent = i18n.t('seq.step', {
        n: a.index + 1, trigger: a.trigger, timed: typeof step?.t === 'number' ? 'yes' : 'no',
        triggered: i18n.qty(a.triggerTime, 3, 's'), at: i18n.qty(a.at, 3, 's'),
        set: step?.set ? 'yes' : 'no', settings: setText(i18n, step?.set),
        ramp: step?.ramp ? 'yes' : 'no', over: i18n.qty(step?.ramp ?? NaN, 3, 's', { trim: true }),
      });
      list.append(li);
    }
    this.shown = s.applied.length;
    if (s.done) {
      // Every step applied and every ramp over: the sliders take over from where it ended.
      this.getSim().clearSchedule();
      this.ended('done');
      this.onActive(false);
    } else {
      this.state(this.i18n.t('seq.state', { why: 'running', applied: this.shown, steps: s.steps }));
    }
  }
}
