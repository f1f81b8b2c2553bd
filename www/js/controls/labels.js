// Words for people, from the string tables (js/i18n): each control's plain label, a short hint
// and the paper's name for it (control.NAME.*), what the readout's verdict, start-up, driver
// and a fall are called, ranges in words. The numbers (range, step, unit, default, symbol) are
// not words: they come from the model's parameter table (controlTable()), the one source of
// truth, and are written the locale's way.

export const TURNING = ['bending', 'lateral-force', 'lateral-shift'];

/** The body's symbols the controls' details explain (term.SYMBOL), in the parameter table. */
export const TERMS = ['h', 'D', 'L', 'H'];

/** The model's fall reasons (readout().failure.reason, FailureReason in types.d.ts). */
export const FALL_REASONS = ['support_lost', 'total_load_lost', 'com_too_low', 'degenerate_support', 'non_finite'];

/** The fall in plain words: "the body tipped over the edge of its support: no paw could land
 * in time to catch it"; `short`: its first part only, for a small frame. */
export function fallWords(i18n, failure, { short = false } = {}) {
  const known = FALL_REASONS.includes(failure.reason);
  if (!known) return i18n.t('fall.unknown');
  const what = i18n.t(`fall.${failure.reason}`);
  return short ? what : i18n.t('fall.full', { what, why: i18n.t(`fall.${failure.reason}.why`) });
}

/** A range in words: "from 10 to 2000 dyn", "from −1 to 1 cm, not including −1 and 1". */
export function rangeWords(i18n, { min, max, unit, minExclusive = false, maxExclusive = false }) {
  const args = { min: i18n.num(min, 6, { trim: true }), max: i18n.num(max, 6, { trim: true }), unit: unit ?? '' };
  const open = minExclusive && maxExclusive ? 'both' : minExclusive ? 'min' : maxExclusive ? 'max' : 'none';
  // Without a unit, no space is left before the comma that may follow it.
  return i18n.t('range.words', { ...args, open }).replace(/ +(?=[,，])/g, '').trim();
}

const NUMBER = '(-?[0-9.]+(?:e[-+]?[0-9]+)?)';
const INTERVAL = new RegExp(`^([[(])${NUMBER}, ${NUMBER}([\\])])(?: ([a-z/^0-9]+))?(.*)$`);

/** An interval of the model's ("[10, 2000] dyn", "(-1, 1) cm") in words, or null. */
function intervalWords(i18n, text) {
  const m = INTERVAL.exec(text.trim());
  if (!m) return null;
  const [, open, lo, hi, close, unit, rest] = m;
  const words = rangeWords(i18n, { min: Number(lo), max: Number(hi), unit: unit ?? '', minExclusive: open === '(', maxExclusive: close === ')' });
  const scaled = SCALED[rest.trim()];
  if (rest.trim() && !scaled) return null;
  return scaled ? i18n.t('range.scaled', { range: words, scaled: scaled }) : words;
}

/** The model's note on a range scaled to the body (Scaling in src/model/params.rs). */
const SCALED = {
  "(for this body's weight)": 'weight',
  "(for this body's half width)": 'half_width',
  "(for this body's maximal limb displacement D)": 'max_displacement',
};

/**
 * The model's message on a value it refused (its ParamError: "invalid NAME = VALUE: valid range
 * is RANGE", which its CLI and API keep as they are) in the locale's words, the parameter's name
 * and its value as given kept: "bending = 3: der gültige Bereich ist von −2 bis 2 rad". A range
 * the page cannot word (a comma list, one of some values) is named as the model writes it; a
 * message of any other form is shown inside the locale's "the model says" (error.model).
 */
export function errorWords(i18n, message) {
  const text = String(message);
  const m = /^invalid (\S+) = (.*?): valid range is (.*)$/s.exec(text);
  if (!m) return i18n.t('error.model', { message: text });
  const [, name, value, range] = m;
  const number = /^a number in (.*)$/.exec(range);
  const list = /^a comma list of (.*)$/.exec(range);
  const one = /^one of (.*)$/.exec(range);
  if (number) {
    const words = intervalWords(i18n, number[1]);
    if (words) return i18n.t('error.notNumber', { name, value, range: words });
  }
  if (list) return i18n.t('error.list', { name, value, names: list[1] });
  if (one) return i18n.t('error.oneOf', { name, value, values: one[1] });
  const words = intervalWords(i18n, range);
  return words ? i18n.t('error.range', { name, value, range: words }) : i18n.t('error.rangeAsIs', { name, value, range });
}
