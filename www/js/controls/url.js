// The page's parameters in its link, named as the CLI flags, so a shared link restores them.
// The link is read once, at load; it is written only by "Copy link" (linkFor), so a reload
// after a lesson does not hand the previous student's settings to the next class.
// A bad value is reported (the parameter, the value as given, what is valid) and the default
// used instead: never silently clamped or dropped. The errors are words to be (a key of the
// string tables and its arguments, or the model's own message): the page words them in the
// locale. Names and values stay as the link has them.
// `locale` (the page's language) is read by js/i18n, and written here.

export const CONTROL_NAMES = ['propulsion', 'bending', 'lateral-force', 'lateral-shift', 'axial-shift'];
export const SPEEDS = ['0.1', '0.25', '0.5', '1', '2', '4'];
const FLAGS = ['0', '1'];

/** A 0/1 switch from the link: null when absent, an error when it is anything else. */
function flag(q, name, errors) {
  if (!q.has(name)) return null;
  const v = q.get(name);
  if (FLAGS.includes(v)) return v === '1';
  errors.push({ key: 'link.flag', args: { name, value: v } });
  return null;
}

/**
 * @param {string} search location.search
 * @param {(name: string, value: number) => void} check throws with a message if invalid
 * @returns {{controls: object, speed: number|null, paused: boolean|null, projector: boolean|null,
 *   embed: boolean, shown: string[]|null, errors: ({key, args}|{message})[]}}
 */
export function readUrl(search, check) {
  const q = new URLSearchParams(search);
  const controls = {};
  const errors = [];
  for (const name of CONTROL_NAMES) {
    if (!q.has(name)) continue;
    const text = q.get(name);
    const value = text.trim() === '' ? NaN : Number(text);
    if (Number.isNaN(value)) {
      errors.push({ key: 'link.notNumber', args: { name, value: text } });
      continue;
    }
    try {
      check(name, value);
      controls[name] = value;
    } catch (e) {
      errors.push({ message: String(e.message ?? e) });
    }
  }
  let speed = null;
  if (q.has('speed')) {
    if (SPEEDS.includes(q.get('speed'))) speed = Number(q.get('speed'));
    else errors.push({ key: 'link.values', args: { name: 'speed', value: q.get('speed'), values: SPEEDS.join(', ') } });
  }
  const paused = flag(q, 'paused', errors);
  const projector = flag(q, 'projector', errors);
  const embed = flag(q, 'embed', errors) === true;
  // Which sliders an embedded page shows: `controls=bending,propulsion` (empty: none).
  let shown = null;
  if (q.has('controls')) {
    const given = q.get('controls');
    const names = given.split(',').map((s) => s.trim()).filter(Boolean);
    const bad = names.filter((n) => !CONTROL_NAMES.includes(n));
    if (bad.length) errors.push({ key: 'link.controls', args: { value: given, bad: bad.map((b) => `"${b}"`).join(', '), count: bad.length, names: CONTROL_NAMES.join(', ') } });
    else shown = names;
  }
  return { controls, speed, paused, projector, embed, shown, errors };
}

/**
 * The link to the page with these settings: the controls that differ from the defaults
 * (signed), the speed unless 1, paused=1 when paused, projector=1, the locale when one was
 * chosen (the link's or the language menu's), and the screen as the hash.
 */
export function linkFor({ controls, defaults, speed, paused, projector, screen, locale = null }, href = location.href) {
  const url = new URL(href);
  const q = new URLSearchParams();
  const old = new URLSearchParams(url.search);
  for (const keep of ['embed', 'controls']) if (old.has(keep)) q.set(keep, old.get(keep));
  for (const name of CONTROL_NAMES) {
    const v = controls[name];
    if (v !== undefined && v !== defaults[name]) q.set(name, String(+v.toFixed(4)));
  }
  if (speed && speed !== 1) q.set('speed', String(speed));
  if (paused) q.set('paused', '1');
  if (projector) q.set('projector', '1');
  if (locale) q.set('locale', locale);
  url.search = q.toString();
  url.hash = screen ? `#${screen}` : '';
  return url.href;
}
