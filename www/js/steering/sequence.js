// Sequenced commands: a schedule of control changes, each triggered at a time or at a limb's
// n-th touchdown (Simulation.setSchedule), edited as JSON, run from a reset, and followed as
// its steps are applied. The schedule's timing is the model's; this module asks and shows.

import { rangesInWords } from '../controls/labels.js';

function setText(set) {
  return Object.entries(set ?? {}).map(([k, v]) => `${k} ${v}`).join(', ');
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
    for (const x of this.examples) this.$('seq-example').append(new Option(x.name, x.id));
    this.$('seq-example').addEventListener('change', () => this.pick());
    this.$('seq-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.run();
    });
    this.$('seq-stop').addEventListener('click', () => this.stop());
    this.pick();
    this.state('none');
  }

  pick() {
    const x = this.examples.find((e) => e.id === this.$('seq-example').value);
    if (!x) return;
    this.$('seq-description').textContent = x.description;
    this.$('seq-json').value = JSON.stringify(x.schedule, null, 2);
    const c = x.start;
    this.$('seq-start-text').textContent = `propulsion ${c.propulsion} dyn, axial shift ${c['axial-shift']} cm`
      + (c.bending || c['lateral-force'] || c['lateral-shift'] ? ', with a turn' : ', straight');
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
      this.error(`The schedule is not valid JSON: ${e.message}`);
      return;
    }
    const probe = this.getSim().fork();
    try {
      probe.setSchedule(schedule); // the error names the step and the field
    } catch (e) {
      this.error(`${e.message ?? e}`);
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
    this.state(`running: 0 of ${schedule.steps.length} steps applied`);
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
    this.state('none');
  }

  /** The model has dropped the schedule for a goal: forget it here too. */
  dropped() {
    if (this.schedule) this.ended('replaced by a goal');
  }

  ended(why) {
    const n = this.schedule.steps.length;
    this.state(`${why}: ${this.shown} of ${n} steps applied`);
    this.schedule = null;
    this.$('seq-stop').disabled = true;
  }

  error(text) {
    this.$('seq-error').textContent = rangesInWords(text);
    this.$('seq-error').hidden = !text;
  }

  state(text) {
    const el = this.$('seq-status');
    if (el.textContent !== text) el.textContent = text;
  }

  /** The state shown on the view while a schedule runs. */
  stateText(r) {
    if (!this.schedule || r.failure) return null;
    return `Following a sequence: ${this.shown} of ${this.schedule.steps.length} steps`;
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
      const when = typeof step?.t === 'number' ? '' : `triggered at ${a.triggerTime.toFixed(3)} s, `;
      li.textContent = `step ${a.index + 1} (${a.trigger}): ${when}applied at t = ${a.at.toFixed(3)} s`
        + (step?.set ? ` — ${setText(step.set)}${step.ramp ? ` over ${step.ramp} s` : ''}` : '');
      list.append(li);
    }
    this.shown = s.applied.length;
    if (s.done) {
      // Every step applied and every ramp over: the sliders take over from where it ended.
      this.getSim().clearSchedule();
      this.ended('done');
      this.onActive(false);
    } else {
      this.state(`running: ${this.shown} of ${s.steps} steps applied`);
    }
  }
}
