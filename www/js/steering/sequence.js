// Sequenced commands: a schedule of control changes, each triggered at a time or at a limb's
// n-th touchdown (Simulation.setSchedule), edited as JSON, run from a reset, and followed as
// its steps are applied. The schedule's timing is the model's; this module asks and shows.

import { namedControls } from '../play/state.js';

const $ = (id) => document.getElementById(id);

function setText(set) {
  return Object.entries(set ?? {}).map(([k, v]) => `${k} ${v}`).join(', ');
}

export class SequencePanel {
  /**
   * @param {object} o examples (exampleSchedules()); getSim(); restart() resets the model (no
   *   goal); load(controls) sets the sliders and the model's targets (names as the sliders');
   *   onStart() before a schedule is set (to stop a goal); onActive(bool)
   */
  constructor(o) {
    Object.assign(this, o);
    this.schedule = null; // the schedule running, as parsed
    this.shown = 0; // applied steps already listed
    for (const x of this.examples) $('seq-example').append(new Option(x.name, x.id));
    $('seq-example').addEventListener('change', () => this.pick());
    $('seq-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.run();
    });
    $('seq-stop').addEventListener('click', () => this.stop());
    this.pick();
    this.state('none');
  }

  pick() {
    const x = this.examples.find((e) => e.id === $('seq-example').value);
    if (!x) return;
    $('seq-description').textContent = x.description;
    $('seq-json').value = JSON.stringify(x.schedule, null, 2);
    const c = x.start;
    $('seq-start-text').textContent = `propulsion ${c.propulsion} dyn, axial shift ${c.axial_shift} cm`
      + (c.bending || c.lateral_force || c.lateral_shift ? ', with a turn' : ', straight');
    this.error('');
  }

  /** The example's starting controls, under the sliders' names. */
  startControls() {
    return namedControls(this.examples.find((e) => e.id === $('seq-example').value).start);
  }

  /** Parse the text, check it on a throwaway copy of the model, then reset and run it. */
  run() {
    let schedule;
    try {
      schedule = JSON.parse($('seq-json').value);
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
    if ($('seq-use-start').checked) this.load(this.startControls());
    this.restart();
    this.from = namedControls(this.getSim().params().controls);
    this.getSim().setSchedule(schedule);
    this.afterSet(schedule);
    this.onActive(true);
  }

  afterSet(schedule) {
    this.schedule = schedule;
    this.shown = 0;
    $('seq-applied').replaceChildren();
    $('seq-stop').disabled = false;
    this.error('');
    this.state(`running: 0 of ${schedule.steps.length} steps applied`);
  }

  /** Before a reset of the model: back to the controls the schedule started from (a reset
   * starts from the model's targets, which the schedule has been moving). */
  beforeReset() {
    if (this.schedule) this.getSim().setControls(this.from);
  }

  /** After a reset of the model: the same schedule again from its start. */
  afterReset() {
    if (!this.schedule) return;
    this.getSim().setSchedule(this.schedule);
    this.afterSet(this.schedule);
  }

  stop() {
    if (!this.schedule) return;
    this.getSim().clearSchedule();
    this.ended('stopped');
    this.onActive(false);
  }

  /** The model has dropped the schedule for a goal: forget it here too. */
  dropped() {
    if (this.schedule) this.ended('replaced by a goal');
  }

  ended(why) {
    const n = this.schedule.steps.length;
    this.state(`${why}: ${this.shown} of ${n} steps applied`);
    this.schedule = null;
    $('seq-stop').disabled = true;
  }

  error(text) {
    $('seq-error').textContent = text;
    $('seq-error').hidden = !text;
  }

  state(text) {
    const el = $('seq-status');
    if (el.textContent !== text) el.textContent = text;
  }

  /** List the steps applied since the last look (a few times a second). */
  update() {
    if (!this.schedule) return;
    const s = this.getSim().scheduleStatus();
    if (!s) return;
    const list = $('seq-applied');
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
