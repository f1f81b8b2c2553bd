// The measures beside the animal: speed, curvature and turning radius under the view, the state
// on it, and the rest (start-up, who steers, position, heading, stride frequency, duty factors
// and their inner/outer ratios, frame timings) one click away. Each is an <output> with its
// label. Curvature and radius are shown for a steady gait only: the model's readout judges the
// last strides by the figures' steady-turn rule (readout().state), and this module only words it,
// in the locale's words and numbers.

/** The model's reasons a gait is no steady turn (readout().unsteady, Unsteady in types.d.ts). */
export const UNSTEADY = ['not_locked', 'wandering', 'circling', 'spinning', 'stalled'];

/** A radius for people: "4.7 cm left", "straight (> 10 m)". */
export function radiusText(i18n, radius) {
  if (!Number.isFinite(radius)) return '–';
  if (Math.abs(radius) > 1000) return i18n.t('radius.straight');
  return i18n.t('radius.value', { radius: i18n.qty(Math.abs(radius), 1, 'cm'), side: radius < 0 ? 'right' : 'left' });
}

/** The state in a few words, from the model's readout (a goal or a schedule may say more). */
export function stateText(i18n, r) {
  if (r.failure) return i18n.t('state.fallen');
  const turn = ['bending', 'lateral-force', 'lateral-shift'].some((n) => r.target[n] !== 0);
  if (r.state === 'starting') return i18n.t(turn ? 'state.startingTurn' : 'state.starting');
  if (r.mode === 'goal') return i18n.t('state.goal');
  if (r.mode === 'schedule') return i18n.t('state.schedule');
  return verdictText(i18n, r);
}

/** The readout's verdict in words: settling (with its strides), walking straight, turning
 * steadily (with its radius) or why the gait is not steady. */
export function verdictText(i18n, r) {
  switch (r.state) {
    case 'settling': return i18n.t('state.settling', { strides: r.strides, needed: r.stridesNeeded });
    case 'straight': return i18n.t('state.straight');
    case 'turning': return i18n.t('state.turning', { radius: radiusText(i18n, r.radius) });
    case 'not_steady': return UNSTEADY.includes(r.unsteady) ? i18n.t(`unsteady.${r.unsteady}`) : i18n.t('state.not_steady');
    case 'fallen': return i18n.t('state.fallen');
    default: return i18n.t('state.starting');
  }
}

/** What a screen reader hears when the verdict changes: the same, without the strides counted
 * while settling (a fall is told by the fall's own alert). */
export function verdictSpeech(i18n, r) {
  if (r.failure || r.state === 'fallen') return null;
  return r.state === 'settling' ? i18n.t('state.settlingSpeech') : verdictText(i18n, r);
}

/** The turning radius measure: a steady gait's radius, else what the gait is in a word. */
function radiusMeasure(i18n, r) {
  if (r.failure) return '–';
  switch (r.state) {
    case 'turning': return radiusText(i18n, r.radius);
    case 'straight': return i18n.t('measure.straight');
    case 'settling': return r.mode === 'manual' ? i18n.t('measure.settling') : '–';
    case 'not_steady': return i18n.t(r.unsteady === 'spinning' ? 'measure.spinning' : 'measure.notSteady');
    default: return '–';
  }
}

/** The start-up's stages (readout().stage) and who steers (readout().mode). */
const STAGES = ['warm-up', 'ramp', 'steering'];
const MODES = ['manual', 'goal', 'schedule'];

export class Measures {
  /** @param {HTMLElement} root the play area (holds the outputs by id); @param i18n its words */
  constructor(root, i18n) {
    this.i18n = i18n;
    this.out = {};
    for (const o of root.querySelectorAll('output[id]')) this.out[o.id] = o;
  }

  set(id, text) {
    const el = this.out[id];
    if (el && el.textContent !== text) el.textContent = text;
  }

  /** @param r the model's readout; @param pose {x, y, yaw} of the body now; @param state text */
  show(r, pose, state) {
    const i18n = this.i18n;
    this.set('out-time', i18n.qty(r.t, 2, 's'));
    this.set('out-state', state);
    this.out['out-state']?.closest('.pa-state')?.setAttribute('data-state', r.failure ? 'fallen' : r.state);
    this.set('out-position', i18n.t('measure.position', { x: i18n.num(pose.x, 1), y: i18n.qty(pose.y, 1, 'cm') }));
    // Degrees counterclockwise from the start's heading (the world x axis), as the grid shows it.
    const deg = (pose.yaw * 180) / Math.PI;
    this.set('out-heading', `${i18n.num(deg - 360 * Math.round(deg / 360), 0)}°`);
    this.set('out-stage', r.failure || !STAGES.includes(r.stage) ? '–' : i18n.t(`stage.${r.stage}`));
    this.set('out-mode', MODES.includes(r.mode) ? i18n.t(`mode.${r.mode}`) : '–');
    this.set('out-judged', r.failure || r.state === 'starting' ? '–' : i18n.t('measure.judged', { strides: r.strides, needed: r.stridesNeeded }));
    this.set('out-spread', i18n.qty(r.spread, 4, '/cm'));
    this.set('out-speed', i18n.qty(r.speed, 2, 'cm/s'));
    this.set('out-curvature', i18n.qty(r.curvature, 3, '/cm'));
    this.set('out-radius', radiusMeasure(i18n, r));
    this.set('out-stride', i18n.qty(r.strideFrequency, 2, 'Hz'));
    ['LF', 'RF', 'LH', 'RH'].forEach((limb) => this.set(`out-duty-${limb.toLowerCase()}`, i18n.num(r.dutyFactors[limb], 2)));
    this.set('out-ratio-fore', i18n.num(r.dutyRatioFore, 2));
    this.set('out-ratio-hind', i18n.num(r.dutyRatioHind, 2));
  }

  timings(t) {
    this.set('perf-model', this.i18n.qty(t.model, 3, 'ms'));
    this.set('perf-draw', this.i18n.qty(t.draw, 3, 'ms'));
  }
}
