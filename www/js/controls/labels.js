// Words for people: each control's plain label, a short hint and the paper's name for it; what
// the readout's verdict, start-up, driver and a fall are called; ranges in words. The numbers
// (range, step, unit, default, symbol) are not here: they come from the model's parameter
// table (controlTable()), the one source of truth.

export const TURNING = ['bending', 'lateral-force', 'lateral-shift'];

/** label: what a student reads, and word: the paper's word, shown beside it (both are in the
 * slider's name, for screen readers and searches); name: the control on its own; short: a
 * one-line hint; paper: the paper's name, with its figure; more: a sentence on what it does. */
export const CONTROL_WORDS = {
  propulsion: {
    label: 'Leg force', word: 'propulsion',
    name: 'Propulsion',
    short: 'How hard each paw on the ground pushes the body on.',
    paper: 'propulsion force',
    more: 'Every paw in stance pushes with this force along its own displacement: more force, faster walking.',
  },
  bending: {
    label: 'Bend the body', word: 'bending',
    name: 'Bending',
    short: 'Curve the spine toward the turn.',
    paper: 'body bending (Fig. 2B)',
    more: 'The shoulders and hips turn by half the angle each, so the body is curved and the paws land on a curve. The paper finds it best below 5 cm/s.',
  },
  'lateral-force': {
    label: 'Push sideways', word: 'lateral force',
    name: 'Lateral force',
    short: 'The front paws push the body toward the turn.',
    paper: 'lateral force (Fig. 2C)',
    more: 'Each front paw on the ground adds a force across the body axis. The paper finds it best at 5 to 15 cm/s.',
  },
  'lateral-shift': {
    label: 'Shift the paws', word: 'lateral shift',
    name: 'Lateral shift',
    short: 'Paws land shifted, so their push points into the turn.',
    paper: 'lateral shift (Fig. 2D)',
    more: 'The paws on the inner side land closer to the midline and the outer ones further out. The paper finds it best above 15 cm/s.',
  },
  'axial-shift': {
    label: 'Land further back', word: 'axial shift',
    name: 'Axial shift',
    short: 'Every paw lands further back: shorter, quicker steps.',
    paper: 'axial shift (Figs. 3-4, 6-7)',
    more: 'Every paw lands a little further back, which shortens the steps, raises the stride frequency and keeps turns stable at low speed.',
  },
};

/** The body's symbols the controls' details use, in plain words (their values come from the
 * parameter table). */
export const TERM_WORDS = {
  h: 'half the body\'s width: how far the shoulders and hips are from its midline',
  D: 'the longest a leg reaches in stance: how far a paw on the ground may be left behind before the leg lifts',
  L: 'the body\'s length',
  H: 'the height of the body\'s centre of mass',
};

/** The plain words for the model's failure reasons (readout().failure.reason). */
export const FALL_WORDS = {
  support_lost: 'the body tipped over the edge of its support: no paw could land in time to catch it',
  total_load_lost: 'the body lifted off its two supporting paws: no weight was left on them',
  com_too_low: 'the body rolled over: it sank too low while on two paws',
  degenerate_support: 'the paws on the ground stood in one line and could not hold the body',
  non_finite: 'the simulation broke down (its numbers stopped being finite)',
};

const MINUS = '\u2212';
const num = (x) => (x < 0 ? MINUS + String(-x) : String(x));

/** A range in words: "from 10 to 2000 dyn", "from −1 to 1 cm, not including −1 and 1". */
export function rangeWords({ min, max, unit, minExclusive = false, maxExclusive = false }) {
  const ends = [minExclusive && min, maxExclusive && max].filter((x) => x !== false).map(num);
  const not = ends.length ? `, not including ${ends.join(' and ')}` : '';
  return `from ${num(min)} to ${num(max)} ${unit}${not}`;
}

/** A message of the model's with its ranges in words: "valid range is [10, 2000] dyn" reads
 * "valid range is from 10 to 2000 dyn", "(-1, 1) cm" "from −1 to 1 cm, not including −1 and 1".
 * (The model writes interval notation, which its CLI and API keep.) */
export function rangesInWords(message) {
  const n = '(-?[0-9.]+(?:e[-+]?[0-9]+)?)';
  const interval = new RegExp(`([[(])${n}, ${n}([\\])])(?: ([a-z/^0-9]+))?`, 'g');
  return String(message).replace(/a number in (?=[[(])/g, 'a number ').replace(interval, (_, open, lo, hi, close, unit) => rangeWords({
    min: Number(lo), max: Number(hi), unit: unit ?? '', minExclusive: open === '(', maxExclusive: close === ')',
  }).replace(/ ,/, ',').trimEnd());
}

/** The readout's verdict on the gait (readout().state), on the view's state chip. */
export const STATE_WORDS = {
  starting: 'Starting: walking straight first',
  startingTurn: 'Starting: walking straight, then turning in',
  settling: 'Settling',
  straight: 'Walking straight',
  turning: 'Turning steadily',
  not_steady: 'Not a steady turn',
  fallen: 'Fell',
};

/** Why a gait is not steady (readout().unsteady), in plain words. */
export const UNSTEADY_WORDS = {
  not_locked: 'not a steady turn: the legs are not stepping in step',
  wandering: 'not a steady turn: the curvature changes from stride to stride',
  circling: 'not a steady turn: at this leg force and axial shift it circles even without steering',
  spinning: 'spinning on the spot',
  stalled: 'not walking: a front paw has stopped stepping',
};

/** The start-up (readout().stage) and who steers (readout().mode), in the More measures. */
export const STAGE_WORDS = { 'warm-up': 'walking straight first', ramp: 'turning in', steering: 'over' };
export const MODE_WORDS = { manual: 'the sliders', goal: 'a goal', schedule: 'a sequence' };
