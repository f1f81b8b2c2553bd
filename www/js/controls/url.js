// The page's parameters in its URL, named as the CLI flags, so a shared link restores them.
// A bad value is reported and replaced by the default, never used.

export const CONTROL_NAMES = ['propulsion', 'bending', 'lateral-force', 'lateral-shift', 'axial-shift'];
const SPEEDS = ['0.1', '0.25', '0.5', '1', '2', '4'];

/**
 * @param {string} search location.search
 * @param {(name: string, value: number) => void} check throws with a message if invalid
 * @returns {{controls: object, speed: number|null, paused: boolean, errors: string[]}}
 */
export function readUrl(search, check) {
  const q = new URLSearchParams(search);
  const controls = {};
  const errors = [];
  for (const name of CONTROL_NAMES) {
    if (!q.has(name)) continue;
    const text = q.get(name);
    const value = text.trim() === '' ? NaN : Number(text);
    try {
      check(name, value);
      controls[name] = value;
    } catch (e) {
      errors.push(Number.isNaN(value) ? `${name} = "${text}" is not a number` : String(e.message ?? e));
    }
  }
  let speed = null;
  if (q.has('speed')) {
    if (SPEEDS.includes(q.get('speed'))) speed = Number(q.get('speed'));
    else errors.push(`speed = "${q.get('speed')}": valid values are ${SPEEDS.join(', ')}`);
  }
  return { controls, speed, paused: q.get('paused') === '1', errors };
}

/** Write the controls (signed values) and speed into the address bar without reloading. */
export function writeUrl(controls, defaults, speed) {
  const q = new URLSearchParams(location.search);
  for (const name of CONTROL_NAMES) {
    const v = controls[name];
    if (v === undefined || v === defaults[name]) q.delete(name);
    else q.set(name, String(+v.toFixed(4)));
  }
  if (speed && speed !== 1) q.set('speed', String(speed)); else q.delete('speed');
  q.delete('paused');
  const s = q.toString();
  history.replaceState(null, '', s ? `?${s}` : location.pathname);
}
