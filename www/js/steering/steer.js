// Goal steering: the page side of the model's controller. Choose a course and a policy and
// start it (or click the view for a point target); while it runs, show its course, what the
// controller is using now and how well it follows, and announce the end. The controller
// itself is the model's (Simulation.setGoal); this module only asks and shows.

import { tagColour } from '../play/draw.js';

const $ = (id) => document.getElementById(id);
const MINUS = '\u2212';

function fmt(x, digits, unit = '') {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  return `${s.startsWith('-') ? MINUS + s.slice(1) : s}${unit ? ' ' + unit : ''}`;
}

function set(id, text) {
  const el = $(id);
  if (el.textContent !== text) el.textContent = text;
}

/** A number from a field, or an error naming the field. */
function number(id, name) {
  const text = $(id).value.trim();
  const v = text === '' ? NaN : Number(text);
  if (!Number.isFinite(v)) throw new Error(`${name}: "${text}" is not a number`);
  return v;
}

export class SteerPanel {
  /**
   * @param {object} o courses, policies, configurations (the model's lists); getSim();
   *   pose() -> {x, y, yaw} of the live model; propulsion() -> the propulsion slider's value;
   *   contrast() -> bool; onStart() once a goal is set (the model has ended any schedule);
   *   onActive(bool) when the controller takes over or hands back
   */
  constructor(o) {
    Object.assign(this, o);
    this.spec = null; // the goal as last given to the model, re-given after a reset
    this.coursePath = null;
    this.announced = false;
    this.coloured = false; // the trace holds controller colours (until a reset without a goal)
    this.cruiseEdited = false;

    for (const c of this.courses) $('steer-course').append(new Option(c.name, c.id));
    for (const p of this.policies) $('steer-policy').append(new Option(p.name, p.id));
    $('steer-policy').value = this.policies.some((p) => p.id === 'best') ? 'best' : this.policies[0].id;
    $('steer-course').addEventListener('change', () => this.showCourse());
    $('steer-policy').addEventListener('change', () => this.showPolicy());
    $('steer-cruise').addEventListener('input', () => { this.cruiseEdited = true; });
    $('steer-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.start();
    });
    $('steer-stop').addEventListener('click', () => this.stop());
    this.showCourse();
    this.showPolicy();
    this.setCruiseDefault(this.propulsion());
    this.legend();
    this.show(null);
  }

  showCourse() {
    const c = this.courses.find((x) => x.id === $('steer-course').value);
    $('steer-course-description').textContent = c.description;
    const radius = c.radius !== null && c.radius !== undefined;
    $('steer-radius-field').hidden = !radius;
    $('steer-radius').disabled = !radius;
    if (radius) $('steer-radius').value = String(c.radius);
    const point = c.id === 'point';
    $('steer-point-field').hidden = !point;
    for (const id of ['steer-ahead', 'steer-left']) $(id).disabled = !point;
  }

  showPolicy() {
    const p = this.policies.find((x) => x.id === $('steer-policy').value);
    $('steer-policy-description').textContent = p.description;
    // Fixed strategies keep the cruise speed (the comparison is of the strategy alone); the
    // paper's and the best policies may slow down for a sharp turn, as animals do.
    $('steer-adapt').checked = !p.id.startsWith('fixed:');
  }

  /** The cruise field follows the propulsion slider until someone types in it. */
  setCruiseDefault(propulsion) {
    if (!this.cruiseEdited) $('steer-cruise').value = String(propulsion);
  }

  /** The goal's common part: policy, cruise, speed adaptation. */
  common() {
    return {
      policy: $('steer-policy').value,
      cruise: number('steer-cruise', 'cruise propulsion'),
      adaptSpeed: $('steer-adapt').checked,
    };
  }

  /** Start the course chosen in the form, from where the animal is now. */
  start() {
    try {
      const course = $('steer-course').value;
      const goal = { course, ...this.common() };
      if (course === 'point') {
        // The form gives the point relative to the animal; the model wants world cm.
        const ahead = number('steer-ahead', 'distance ahead');
        const left = number('steer-left', 'distance to the left');
        const { x, y, yaw } = this.pose();
        goal.x = x + ahead * Math.cos(yaw) - left * Math.sin(yaw);
        goal.y = y + ahead * Math.sin(yaw) + left * Math.cos(yaw);
      } else if (!$('steer-radius').disabled) {
        goal.radius = number('steer-radius', 'radius');
      }
      this.setGoal(goal);
    } catch (e) {
      this.error(e.message ?? String(e));
    }
  }

  /** A point target at world (x, y), with the policy and cruise of the form. */
  placePoint(x, y) {
    try {
      $('steer-course').value = 'point';
      this.showCourse();
      this.setGoal({ course: 'point', x, y, ...this.common() });
    } catch (e) {
      this.error(e.message ?? String(e));
    }
  }

  setGoal(goal) {
    this.getSim().setGoal(goal); // throws with the bad field, value and range; ends a schedule
    this.onStart();
    this.spec = goal;
    this.afterSet();
    this.error('');
    this.onActive(true);
  }

  afterSet() {
    this.coursePath = this.getSim().coursePath();
    this.announced = false; // the end of this course is not announced yet
    this.coloured = true;
    set('steer-announce', '');
    $('steer-stop').disabled = false;
  }

  /** Back to manual control (the model keeps the controls the controller last applied). */
  stop() {
    if (!this.spec) return;
    this.getSim().clearGoal();
    this.spec = null;
    this.coursePath = null;
    $('steer-stop').disabled = true;
    this.show(null);
    this.onActive(false);
  }

  /** After the model was reset: the same goal again, from the start pose. */
  afterReset() {
    if (this.spec) {
      this.getSim().setGoal(this.spec);
      this.afterSet();
    } else {
      this.coloured = false; // a new trace, without a controller's colours
      this.show(null);
    }
  }

  error(text) {
    $('steer-error').textContent = text;
    $('steer-error').hidden = !text;
  }

  /** Poll the controller's status (a few times a second). */
  update() {
    if (!this.spec) return;
    const s = this.getSim().steerStatus();
    this.show(s);
    if (s && s.finished && !this.announced) {
      this.announced = true;
      const errors = `path error ${fmt(s.pathErrorRms, 2, 'cm')} RMS, ${fmt(s.pathErrorMax, 2, 'cm')} at most`;
      set('steer-announce', s.reached
        ? `Goal reached in ${fmt(s.timeToGoal, 1, 's')} with ${this.policyName(s.policy)}: ${errors}.`
        : `The course ended after ${fmt(s.elapsed, 1, 's')} without reaching the goal (${(100 * s.progress).toFixed(0)} % done): ${errors}.`);
    }
  }

  policyName(id) {
    return this.policies.find((p) => p.id === id)?.name ?? id;
  }

  show(s) {
    $('steer-status').hidden = !s;
    $('steer-legend-box').hidden = !(s || this.coloured);
    if (!s) return;
    set('steer-config', s.fell ? 'fell' : s.configurationName);
    set('steer-curvature', fmt(s.desiredCurvature, 3, '/cm'));
    set('steer-progress', `${(100 * s.progress).toFixed(0)} %`);
    $('steer-progress-bar').value = s.progress;
    set('steer-path-error', fmt(s.pathError, 2, 'cm'));
    set('steer-time', s.reached ? fmt(s.timeToGoal, 2, 's') : `– (${fmt(s.elapsed, 1, 's')} so far)`);
    set('steer-path-rms', `${fmt(s.pathErrorRms, 2, 'cm')} / ${fmt(s.pathErrorMax, 2, 'cm')}`);
    for (const li of $('steer-legend').children) li.classList.toggle('now', Number(li.dataset.tag) === s.tag);
  }

  /** The trace legend: one swatch per configuration, in the canvas's colours. */
  legend() {
    const ul = $('steer-legend');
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
}
