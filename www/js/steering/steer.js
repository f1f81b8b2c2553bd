// Goal steering: the page side of the model's controller. Choose a course and a policy and
// start it (or, with the goal tool, tap the view for a point target); while it runs, show its
// course, what the controller is using now and how well it follows; when it ends, announce it
// and hand the sliders back with the controls in use. The controller itself is the model's
// (Simulation.setGoal); this module only asks and shows. It looks things up in its own root.

import { tagColour } from '../play/draw.js';
import { fmt, verdictText } from '../play/measures.js';
import { rangesInWords } from '../controls/labels.js';

/** A number from a field, or an error naming the field. */
function number(input, name) {
  const text = input.value.trim();
  const v = text === '' ? NaN : Number(text);
  if (!Number.isFinite(v)) throw new Error(`${name}: "${text}" is not a number`);
  return v;
}

export class SteerPanel {
  /**
   * @param {HTMLElement} root the goal panel
   * @param {object} o courses, policies, configurations (the model's lists); getSim();
   *   pose() -> {x, y, yaw} of the live model; propulsion() -> the propulsion slider's value;
   *   contrast() -> bool; onStart() once a goal is set (the model has ended any schedule);
   *   onActive(bool) when the controller takes over or hands back; notice(text) puts a
   *   message on the view ('' takes it away), where a goal tapped on the view is refused
   */
  constructor(root, o) {
    Object.assign(this, o);
    this.$ = (id) => root.querySelector(`#${id}`);
    this.spec = null; // the goal as given to the model, while it steers
    this.coursePath = null; // drawn while the goal steers, and after it is reached until a reset
    this.done = null; // the last goal's ending, in words, until a reset or a new goal
    this.coloured = false; // the trace holds controller colours (until a reset)
    this.cruiseEdited = false;
    this.defaults = {};
    this.notice ??= () => {};

    for (const c of this.courses) this.$('steer-course').append(new Option(c.name, c.id));
    for (const p of this.policies) this.$('steer-policy').append(new Option(p.name, p.id));
    this.defaults.policy = this.policies.some((p) => p.id === 'best') ? 'best' : this.policies[0].id;
    this.defaults.course = this.$('steer-course').value;
    this.$('steer-policy').value = this.defaults.policy;
    for (const id of ['steer-ahead', 'steer-left']) this.defaults[id] = this.$(id).value;
    this.$('steer-course').addEventListener('change', () => this.showCourse());
    this.$('steer-policy').addEventListener('change', () => this.showPolicy());
    this.$('steer-cruise').addEventListener('input', () => { this.cruiseEdited = true; });
    this.$('steer-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.start();
    });
    this.$('steer-stop').addEventListener('click', () => this.stop());
    this.$('steer-new').addEventListener('click', () => {
      this.setUp(true);
      this.$('steer-course').focus();
    });
    this.showCourse();
    this.showPolicy();
    this.setCruiseDefault(this.propulsion());
    this.legend();
    this.show(null);
  }

  showCourse() {
    const c = this.courses.find((x) => x.id === this.$('steer-course').value);
    // The point course: the Goal tool makes a tap on the view the point (the model's own words
    // for it speak of a click, which the view takes only with that tool on).
    this.$('steer-course-description').textContent = c.id === 'point'
      ? 'A point: the one in the fields below, relative to the animal, or one tapped on the view with the Goal tool.'
      : c.description;
    const radius = c.radius !== null && c.radius !== undefined;
    this.$('steer-radius-field').hidden = !radius;
    this.$('steer-radius').disabled = !radius;
    if (radius) this.$('steer-radius').value = String(c.radius);
    const point = c.id === 'point';
    this.$('steer-point-field').hidden = !point;
    for (const id of ['steer-ahead', 'steer-left']) this.$(id).disabled = !point;
  }

  showPolicy() {
    const p = this.policies.find((x) => x.id === this.$('steer-policy').value);
    this.$('steer-policy-description').textContent = p.description;
    // Fixed strategies keep the cruise speed (the comparison is of the strategy alone); the
    // paper's and the best policies may slow down for a sharp turn, as animals do.
    this.$('steer-adapt').checked = !p.id.startsWith('fixed:');
  }

  /** The cruise field follows the propulsion slider until someone types in it. */
  setCruiseDefault(propulsion) {
    if (!this.cruiseEdited) this.$('steer-cruise').value = String(propulsion);
  }

  /** The goal's common part: policy, cruise, speed adaptation. */
  common() {
    return {
      policy: this.$('steer-policy').value,
      cruise: number(this.$('steer-cruise'), 'cruise propulsion'),
      adaptSpeed: this.$('steer-adapt').checked,
    };
  }

  /** Start the course chosen in the form, from where the animal is now. */
  start() {
    try {
      const course = this.$('steer-course').value;
      const goal = { course, ...this.common() };
      if (course === 'point') {
        // The form gives the point relative to the animal; the model wants world cm.
        const ahead = number(this.$('steer-ahead'), 'distance ahead');
        const left = number(this.$('steer-left'), 'distance to the left');
        const { x, y, yaw } = this.pose();
        goal.x = x + ahead * Math.cos(yaw) - left * Math.sin(yaw);
        goal.y = y + ahead * Math.sin(yaw) + left * Math.cos(yaw);
      } else if (!this.$('steer-radius').disabled) {
        goal.radius = number(this.$('steer-radius'), 'radius');
      }
      this.setGoal(goal);
    } catch (e) {
      this.error(e.message ?? String(e));
    }
  }

  /** A point target at world (x, y), with the policy and cruise of the form. */
  placePoint(x, y) {
    try {
      this.$('steer-course').value = 'point';
      this.showCourse();
      this.setGoal({ course: 'point', x, y, ...this.common() });
    } catch (e) {
      this.error(e.message ?? String(e));
    }
  }

  setGoal(goal) {
    const sim = this.getSim();
    if (sim.failed()) throw new Error('the model has fallen: reset it before giving it a goal');
    sim.setGoal(goal); // throws with the bad field, value and range; ends a schedule
    this.onStart();
    this.spec = goal;
    this.afterSet();
    this.error('');
    this.setUp(false);
    this.onActive(true);
  }

  /**
   * The panel either sets a goal up (the form) or follows one (what it is, the controller's
   * status and the trace's colours): never both, so the panel is no taller during a goal than
   * before it (a tablet's page keeps its height).
   */
  setUp(on) {
    this.$('steer-setup').hidden = !on;
    this.$('steer-start').hidden = !on;
    this.$('steer-new').hidden = true; // until the goal has ended by itself
    this.$('steer-summary').hidden = on;
    if (on) {
      this.$('steer-status').hidden = true;
      this.$('steer-legend-box').hidden = true;
      this.announce('');
    } else if (this.spec) {
      this.$('steer-summary').textContent = this.summary(this.spec);
    }
  }

  /** The goal in words: "Circle of 10 cm radius, Best configuration, cruise 330 dyn". */
  summary(goal) {
    const course = this.courses.find((c) => c.id === goal.course)?.name ?? goal.course;
    const where = goal.course === 'point' ? ' (a point)' : goal.radius ? ` of ${goal.radius} cm radius` : '';
    return `Following: ${course}${where}, ${this.policyName(goal.policy)}, cruise leg force ${goal.cruise} dyn${goal.adaptSpeed ? ', slowing for sharp turns' : ''}.`;
  }

  /** The model has (again) taken the goal in `spec`. */
  afterSet() {
    this.coursePath = this.getSim().coursePath();
    this.done = null;
    this.coloured = true;
    this.announce('');
    this.$('steer-stop').disabled = false;
  }

  /** Back to manual control: the model keeps the controls the controller last applied, and the
   * sliders take them. `ending` says why, when the course ended by itself. */
  stop(ending = null) {
    if (!this.spec) return;
    this.getSim().clearGoal();
    this.spec = null;
    if (!ending) this.coursePath = null;
    this.done = ending;
    this.$('steer-stop').disabled = true;
    // Stopped by hand: back to setting one up. Ended by itself: its outcome stays in view,
    // with the way back to the form.
    if (!ending) this.setUp(true);
    else this.$('steer-new').hidden = false;
    this.onActive(false);
  }

  /** The model is about to be reset: the goal, if any, is over, and so is its drawing. */
  beforeReset() {
    this.stop();
    this.coursePath = null;
    this.done = null;
    this.coloured = false; // a new trace, without a controller's colours
    this.announce('');
    this.show(null);
    this.setUp(true);
  }

  /** A goal that could not start: said in the panel and on the view, where a tap set it. */
  error(message) {
    const text = rangesInWords(message);
    this.$('steer-error').textContent = text;
    this.$('steer-error').hidden = !text;
    if (text) this.notice(`No goal: ${text}.`);
    else if (this.noticed) this.notice('');
    this.noticed = Boolean(text);
  }

  announce(text) {
    const el = this.$('steer-announce');
    if (el.textContent !== text) el.textContent = text;
  }

  /** Poll the controller's status (a few times a second); hand back once the course ends. */
  update() {
    if (!this.spec) return;
    const s = this.getSim().steerStatus();
    this.show(s);
    if (s && s.finished) {
      // A point has no path to follow, so no path error.
      const errors = Number.isFinite(s.pathErrorRms) ? `: path error ${fmt(s.pathErrorRms, 2, 'cm')} RMS, ${fmt(s.pathErrorMax, 2, 'cm')} at most` : '';
      const text = s.reached
        ? `Goal reached in ${fmt(s.timeToGoal, 1, 's')} with ${this.policyName(s.policy)}${errors}. The sliders are yours again.`
        : `The course ended after ${fmt(s.elapsed, 1, 's')} without reaching the goal (${(100 * s.progress).toFixed(0)} % done)${errors}. The sliders are yours again.`;
      this.announce(text);
      this.stop(s.reached ? `goal reached in ${fmt(s.timeToGoal, 1, 's')}` : 'the course ended before the goal');
    }
  }

  /** The state shown on the view, while a goal steers or just after one ended. */
  state(r) {
    if (r.failure) return null;
    if (this.spec) {
      const s = this.getSim().steerStatus();
      return s ? `To the goal, ${(100 * s.progress).toFixed(0)} %: ${s.configurationName}` : null;
    }
    return this.done ? `${verdictText(r)} (${this.done})` : null;
  }

  policyName(id) {
    return this.policies.find((p) => p.id === id)?.name ?? id;
  }

  show(s) {
    if (!s) {
      this.$('steer-status').hidden = true;
      this.$('steer-legend-box').hidden = !this.coloured || !this.$('steer-setup').hidden;
      return;
    }
    this.$('steer-status').hidden = false;
    this.$('steer-legend-box').hidden = false;
    const set = (id, text) => {
      const el = this.$(id);
      if (el.textContent !== text) el.textContent = text;
    };
    set('steer-config', s.fell ? 'fell' : s.configurationName);
    set('steer-curvature', fmt(s.desiredCurvature, 3, '/cm'));
    // Reached is all of the course, whatever share of its length was walked to get there.
    set('steer-progress', s.reached ? 'reached' : `${(100 * s.progress).toFixed(0)} %`);
    this.$('steer-progress-bar').value = s.reached ? 1 : s.progress;
    set('steer-path-error', Number.isFinite(s.pathError) ? fmt(s.pathError, 2, 'cm') : 'no path (a point)');
    set('steer-time', s.reached ? fmt(s.timeToGoal, 2, 's') : `– (${fmt(s.elapsed, 1, 's')} so far)`);
    set('steer-path-rms', Number.isFinite(s.pathErrorRms) ? `${fmt(s.pathErrorRms, 2, 'cm')} / ${fmt(s.pathErrorMax, 2, 'cm')}` : 'no path (a point)');
    for (const li of this.$('steer-legend').children) li.classList.toggle('now', Number(li.dataset.tag) === s.tag);
  }

  /** The trace legend: one swatch per configuration, in the canvas's colours. */
  legend() {
    const ul = this.$('steer-legend');
    ul.replaceChildren();
    const contrast = this.contrast();
    for (const c of this.configurations) {
      const li = document.createElement('li');
      li.dataset.tag = String(c.tag);
      const key = document.createElement('span');
      key.className = c.tag === 0 ? 'swatch manual' : 'swatch';
      key.style.borderTopColor = tagColour(c.tag, contrast); // CSSOM, which the CSP allows
      li.append(key, c.tag === 0 ? `${c.name} (dashed)` : c.name);
      ul.append(li);
    }
  }

  /** The form's first values again (Reset all): the markup's, the policy the page starts
   * with, and the cruise following the leg force again. */
  resetForm() {
    this.beforeReset();
    this.$('steer-form').reset();
    this.$('steer-course').value = this.defaults.course;
    this.$('steer-policy').value = this.defaults.policy;
    for (const id of ['steer-ahead', 'steer-left']) this.$(id).value = this.defaults[id];
    this.cruiseEdited = false;
    this.showCourse();
    this.showPolicy();
    this.setCruiseDefault(this.propulsion());
    this.error('');
  }
}
