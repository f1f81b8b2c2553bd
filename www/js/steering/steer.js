// Goal steering: the page side of the model's controller. Choose a course and a policy and
// start it (or, with the goal tool, tap the view for a point target); while it runs, show its
// course, what the controller is using now and how well it follows; when it ends, announce it
// and hand the sliders back with the controls in use. The controller itself is the model's
// (Simulation.setGoal); this module only asks and shows. It looks things up in its own root.

import { tagColour } from '../play/draw.js';
import { verdictText } from '../play/measures.js';
import { errorWords } from '../controls/labels.js';

/** An error already in the locale's words (not the model's). */
class Words extends Error {}

/** A number from a field, or an error naming the field (its label's key `field`). */
function number(i18n, input, field) {
  const text = input.value.trim();
  const v = text === '' ? NaN : Number(text);
  if (!Number.isFinite(v)) throw new Words(i18n.t('error.field', { field: i18n.t(field), value: text }));
  return v;
}

/** The model's lists' names and descriptions (courses, policies, configurations) by their id,
 * the model's own words where the tables lack one. */
const FAMILIES = {
  course: (id, part) => `course.${id}.${part}`,
  policy: (id, part) => `policy.${id}.${part}`,
  config: (id, part) => `config.${id}.${part}`,
};
export function listWords(i18n, kind, item, part = 'name') {
  const key = FAMILIES[kind](item.id, part);
  return i18n.has(key) ? i18n.t(key) : item[part];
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

    const i18n = this.i18n;
    for (const c of this.courses) this.$('steer-course').append(new Option(listWords(i18n, 'course', c), c.id));
    for (const p of this.policies) this.$('steer-policy').append(new Option(listWords(i18n, 'policy', p), p.id));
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
    this.$('steer-course-description').textContent = listWords(this.i18n, 'course', c, 'description');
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
    this.$('steer-policy-description').textContent = listWords(this.i18n, 'policy', p, 'description');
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
      cruise: number(this.i18n, this.$('steer-cruise'), 'goal.cruise'),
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
        const ahead = number(this.i18n, this.$('steer-ahead'), 'goal.ahead');
        const left = number(this.i18n, this.$('steer-left'), 'goal.left');
        const { x, y, yaw } = this.pose();
        goal.x = x + ahead * Math.cos(yaw) - left * Math.sin(yaw);
        goal.y = y + ahead * Math.sin(yaw) + left * Math.cos(yaw);
      } else if (!this.$('steer-radius').disabled) {
        goal.radius = number(this.i18n, this.$('steer-radius'), 'goal.radius');
      }
      this.setGoal(goal);
    } catch (e) {
      this.error(e);
    }
  }

  /** A point target at world (x, y), with the policy and cruise of the form. */
  placePoint(x, y) {
    try {
      this.$('steer-course').value = 'point';
      this.showCourse();
      this.setGoal({ course: 'point', x, y, ...this.common() });
    } catch (e) {
      this.error(e);
    }
  }

  setGoal(goal) {
    const sim = this.getSim();
    if (sim.failed()) throw new Words(this.i18n.t('goal.fallen'));
    sim.setGoal(goal); // throws with the bad field, value and range; ends a schedule
    this.onStart();
    this.spec = goal;
    this.afterSet();
    this.error(null);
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
    const i18n = this.i18n;
    const c = this.courses.find((x) => x.id === goal.course);
    return i18n.t('goal.summary', {
      course: c ? listWords(i18n, 'course', c) : goal.course,
      where: goal.course === 'point' ? 'point' : goal.radius ? 'radius' : 'none',
      radius: i18n.qty(goal.radius ?? NaN, 1, 'cm', { trim: true }),
      policy: this.policyName(goal.policy),
      cruise: i18n.qty(goal.cruise, 0, 'dyn'),
      adapt: goal.adaptSpeed ? 'yes' : 'no',
    });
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

  /** A goal that could not start (an Error, the model's or the page's; null: none): said in the
   * panel and on the view, where a tap set it. */
  error(e) {
    const text = !e ? '' : e instanceof Words ? e.message : errorWords(this.i18n, e.message ?? e);
    this.$('steer-error').textContent = text;
    this.$('steer-error').hidden = !text;
    if (text) this.notice(this.i18n.t('goal.none', { why: text }));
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
      const i18n = this.i18n;
      const args = {
        time: i18n.qty(s.reached ? s.timeToGoal : s.elapsed, 1, 's'),
        policy: this.policyName(s.policy),
        done: i18n.pct(s.progress),
        path: Number.isFinite(s.pathErrorRms) ? 'yes' : 'no',
        rms: i18n.qty(s.pathErrorRms, 2, 'cm'),
        max: i18n.qty(s.pathErrorMax, 2, 'cm'),
      };
      this.announce(i18n.t(s.reached ? 'goal.reached' : 'goal.ended', args));
      this.stop(s.reached ? i18n.t('goal.reachedShort', args) : i18n.t('goal.endedShort'));
    }
  }

  /** The state shown on the view, while a goal steers or just after one ended. */
  state(r) {
    if (r.failure) return null;
    if (this.spec) {
      const s = this.getSim().steerStatus();
      return s ? this.i18n.t('goal.state', { done: this.i18n.pct(s.progress), config: this.configName(s) }) : null;
    }
    return this.done ? this.i18n.t('goal.after', { verdict: verdictText(this.i18n, r), done: this.done }) : null;
  }

  policyName(id) {
    const p = this.policies.find((x) => x.id === id);
    return p ? listWords(this.i18n, 'policy', p) : id;
  }

  /** What the controller uses now (a steer status's configuration, by its tag). */
  configName(s) {
    const c = this.configurations.find((x) => x.tag === s.tag);
    return c ? listWords(this.i18n, 'config', c) : s.configurationName;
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
    const i18n = this.i18n;
    set('steer-config', s.fell ? i18n.t('goal.fell') : this.configName(s));
    set('steer-curvature', i18n.qty(s.desiredCurvature, 3, '/cm'));
    // Reached is all of the course, whatever share of its length was walked to get there.
    set('steer-progress', s.reached ? i18n.t('goal.reachedWord') : i18n.pct(s.progress));
    this.$('steer-progress-bar').value = s.reached ? 1 : s.progress;
    set('steer-path-error', Number.isFinite(s.pathError) ? i18n.qty(s.pathError, 2, 'cm') : i18n.t('goal.noPath'));
    set('steer-time', s.reached ? i18n.qty(s.timeToGoal, 2, 's') : i18n.t('goal.soFar', { time: i18n.qty(s.elapsed, 1, 's') }));
    set('steer-path-rms', Number.isFinite(s.pathErrorRms) ? i18n.t('goal.rmsMax', { rms: i18n.qty(s.pathErrorRms, 2, 'cm'), max: i18n.qty(s.pathErrorMax, 2, 'cm') }) : i18n.t('goal.noPath'));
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
      const name = listWords(this.i18n, 'config', c);
      li.append(key, c.tag === 0 ? this.i18n.t('goal.dashed', { name }) : name);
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
    this.error(null);
  }
}
