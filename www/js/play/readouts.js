// Live readouts, each an <output> labelled with its quantity, from the model's low-rate readout.

const MINUS = '\u2212';

function fmt(x, digits, unit) {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  return `${s.startsWith('-') ? MINUS + s.slice(1) : s}${unit ? ' ' + unit : ''}`;
}

function set(id, text) {
  const el = document.getElementById(id);
  if (el.textContent !== text) el.textContent = text;
}

/** @param r the model's readout; @param pose {x, y, yaw} of the body now (from the frame) */
export function showReadout(r, pose) {
  set('out-time', fmt(r.t, 2, 's'));
  set('out-position', `${fmt(pose.x, 1, '')}, ${fmt(pose.y, 1, 'cm')}`);
  // Degrees counterclockwise from the start's heading (the world x axis), as the grid shows it.
  const deg = (pose.yaw * 180) / Math.PI;
  set('out-heading', fmt(deg - 360 * Math.round(deg / 360), 0, '°'));
  set('out-stage', r.failure ? 'fallen' : r.stage);
  set('out-mode', r.mode);
  set('out-speed', fmt(r.speed, 2, 'cm/s'));
  set('out-curvature', fmt(r.curvature, 3, '/cm'));
  const radius = r.radius === null || r.radius === undefined ? null : r.radius;
  set('out-radius', radius !== null && Math.abs(radius) > 1000 ? '> 10 m' : fmt(radius === null ? null : Math.abs(radius), 1, radius === null ? '' : r.radius < 0 ? 'cm (right)' : 'cm (left)'));
  set('out-stride', fmt(r.stride_frequency, 2, 'Hz'));
  ['lf', 'rf', 'lh', 'rh'].forEach((limb, i) => set(`out-duty-${limb}`, fmt(r.duty_factors[i], 2, '')));
  set('out-ratio-fore', fmt(r.duty_ratio_fore, 2, ''));
  set('out-ratio-hind', fmt(r.duty_ratio_hind, 2, ''));
}

export function showTimings(t) {
  set('perf-model', fmt(t.model, 3, 'ms'));
  set('perf-draw', fmt(t.draw, 3, 'ms'));
}
