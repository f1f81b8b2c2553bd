// The measures beside the animal: speed, curvature and turning radius under the view, the state
// on it, and the rest (stage, control, position, heading, stride frequency, duty factors and
// their inner/outer ratios, frame timings) one click away. Each is an <output> with its label.

import { FALL_WORDS } from '../controls/labels.js';

const MINUS = '\u2212';

export function fmt(x, digits, unit) {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  const t = s.startsWith('-') && Number(s) !== 0 ? MINUS + s.slice(1) : s.replace(/^-/, '');
  return `${t}${unit ? ' ' + unit : ''}`;
}

/** The fall in plain words: "the body tipped over ..." from the model's failure readout. */
export function fallWords(failure) {
  return FALL_WORDS[failure.reason] ?? failure.text;
}

/** The state in a few words, from the model's readout (a goal or a schedule may say more). */
export function stateText(r) {
  if (r.failure) return `Fell: ${fallWords(r.failure).replace(/:.*$/, '')}`;
  if (r.stage === 'warm-up') return 'Starting: walking straight first';
  if (r.mode === 'goal') return 'Steering to a goal';
  if (r.mode === 'schedule') return 'Following a sequence';
  if (r.stage === 'ramp') return 'Turning in';
  return 'Walking';
}

export class Measures {
  /** @param {HTMLElement} root the play area (holds the outputs by id) */
  constructor(root) {
    this.out = {};
    for (const o of root.querySelectorAll('output[id]')) this.out[o.id] = o;
  }

  set(id, text) {
    const el = this.out[id];
    if (el && el.textContent !== text) el.textContent = text;
  }

  /** @param r the model's readout; @param pose {x, y, yaw} of the body now; @param state text */
  show(r, pose, state) {
    this.set('out-time', fmt(r.t, 2, 's'));
    this.set('out-state', state);
    this.set('out-position', `${fmt(pose.x, 1, '')}, ${fmt(pose.y, 1, 'cm')}`);
    // Degrees counterclockwise from the start's heading (the world x axis), as the grid shows it.
    const deg = (pose.yaw * 180) / Math.PI;
    this.set('out-heading', fmt(deg - 360 * Math.round(deg / 360), 0, '°'));
    this.set('out-stage', r.failure ? 'fallen' : r.stage);
    this.set('out-mode', r.mode);
    this.set('out-speed', fmt(r.speed, 2, 'cm/s'));
    this.set('out-curvature', fmt(r.curvature, 3, '/cm'));
    const k = r.radius;
    let radius = Number.isFinite(r.curvature) ? 'straight' : '–';
    if (k !== null && k !== undefined && Number.isFinite(k)) {
      radius = Math.abs(k) > 1000 ? 'straight (> 10 m)' : `${fmt(Math.abs(k), 1, 'cm')} ${k < 0 ? 'right' : 'left'}`;
    }
    this.set('out-radius', radius);
    this.set('out-stride', fmt(r.strideFrequency, 2, 'Hz'));
    ['LF', 'RF', 'LH', 'RH'].forEach((limb) => this.set(`out-duty-${limb.toLowerCase()}`, fmt(r.dutyFactors[limb], 2, '')));
    this.set('out-ratio-fore', fmt(r.dutyRatioFore, 2, ''));
    this.set('out-ratio-hind', fmt(r.dutyRatioHind, 2, ''));
  }

  timings(t) {
    this.set('perf-model', fmt(t.model, 3, 'ms'));
    this.set('perf-draw', fmt(t.draw, 3, 'ms'));
  }
}
