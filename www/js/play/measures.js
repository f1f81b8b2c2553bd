// The measures beside the animal: speed, curvature and turning radius under the view, the state
// on it, and the rest (start-up, who steers, position, heading, stride frequency, duty factors
// and their inner/outer ratios, frame timings) one click away. Each is an <output> with its
// label. Curvature and radius are shown for a steady gait only: the model's readout judges the
// last strides by the figures' steady-turn rule (readout().state), and this module only words it.

import { FALL_WORDS, STATE_WORDS, UNSTEADY_WORDS, STAGE_WORDS, MODE_WORDS } from '../controls/labels.js';

const MINUS = '\u2212';

export function fmt(x, digits, unit) {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  const t = s.startsWith('-') && Number(s) !== 0 ? MINUS + s.slice(1) : s.replace(/^-/, '');
  return `${t}${unit ? ' ' + unit : ''}`;
}

const capital = (s) => s.charAt(0).toUpperCase() + s.slice(1);

/** The fall in plain words: "the body tipped over ..." from the model's failure readout. */
export function fallWords(failure) {
  return FALL_WORDS[failure.reason] ?? failure.text;
}

/** The fall's reason in a few words (the part before the colon). */
export function fallShort(failure) {
  return fallWords(failure).replace(/:.*$/, '');
}

/** A radius for people: "4.7 cm left", "straight (> 10 m)". */
export function radiusText(radius) {
  if (!Number.isFinite(radius)) return '–';
  return Math.abs(radius) > 1000 ? 'straight (> 10 m)' : `${fmt(Math.abs(radius), 1, 'cm')} ${radius < 0 ? 'right' : 'left'}`;
}

/** The state in a few words, from the model's readout (a goal or a schedule may say more). */
export function stateText(r) {
  if (r.failure) return STATE_WORDS.fallen;
  const turn = ['bending', 'lateral-force', 'lateral-shift'].some((n) => r.target[n] !== 0);
  if (r.state === 'starting') return turn ? STATE_WORDS.startingTurn : STATE_WORDS.starting;
  if (r.mode === 'goal') return 'Steering to a goal';
  if (r.mode === 'schedule') return 'Following a sequence';
  return verdictText(r);
}

/** The readout's verdict in words: settling (with its strides), walking straight, turning
 * steadily (with its radius) or why the gait is not steady. */
export function verdictText(r) {
  switch (r.state) {
    case 'settling': return `${STATE_WORDS.settling}: ${r.strides} of ${r.stridesNeeded} strides`;
    case 'straight': return STATE_WORDS.straight;
    case 'turning': return `${STATE_WORDS.turning}, radius ${radiusText(r.radius)}`;
    case 'not_steady': return capital(UNSTEADY_WORDS[r.unsteady] ?? STATE_WORDS.not_steady);
    case 'fallen': return STATE_WORDS.fallen;
    default: return STATE_WORDS.starting;
  }
}

/** What a screen reader hears when the verdict changes: the same, lower case ("turning
 * steadily, radius 4.7 cm left"; a fall is told by the fall's own alert). */
export function verdictSpeech(r) {
  if (r.failure || r.state === 'fallen') return null;
  const text = verdictText(r);
  return r.state === 'settling' ? STATE_WORDS.settling.toLowerCase() : text.charAt(0).toLowerCase() + text.slice(1);
}

/** The turning radius measure: a steady gait's radius, else what the gait is in a word. */
function radiusMeasure(r) {
  if (r.failure) return '–';
  switch (r.state) {
    case 'turning': return radiusText(r.radius);
    case 'straight': return 'straight';
    case 'settling': return r.mode === 'manual' ? 'settling' : '–';
    case 'not_steady': return r.unsteady === 'spinning' ? 'spinning' : 'not steady';
    default: return '–';
  }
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
    this.out['out-state']?.closest('.pa-state')?.setAttribute('data-state', r.failure ? 'fallen' : r.state);
    this.set('out-position', `${fmt(pose.x, 1, '')}, ${fmt(pose.y, 1, 'cm')}`);
    // Degrees counterclockwise from the start's heading (the world x axis), as the grid shows it.
    const deg = (pose.yaw * 180) / Math.PI;
    this.set('out-heading', fmt(deg - 360 * Math.round(deg / 360), 0, '°'));
    this.set('out-stage', r.failure ? '–' : STAGE_WORDS[r.stage] ?? r.stage);
    this.set('out-mode', MODE_WORDS[r.mode] ?? r.mode);
    this.set('out-judged', r.failure || r.state === 'starting' ? '–' : `${r.strides} of ${r.stridesNeeded} strides`);
    this.set('out-spread', fmt(r.spread, 4, '/cm'));
    this.set('out-speed', fmt(r.speed, 2, 'cm/s'));
    this.set('out-curvature', fmt(r.curvature, 3, '/cm'));
    this.set('out-radius', radiusMeasure(r));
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
