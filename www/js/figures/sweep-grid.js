// The paper's sweep grids: propulsion (x) against one strategy's intensity, or a pair's t (y),
// with the pair's signs alike (the paper's Fig. 9) or opposed (antagonistic configurations). The
// grid itself is the model's (panelPlan: the cells of `quadturn figures`' panels, index for
// index), computed column by column (panelColumn: cells that share propulsion and axial shift,
// one warm-up each); its CSV is the CLI's (panelCsv). Here: texts that say what a grid and a
// cell are.

import { panelPlan, panelCsv } from '../../pkg/quadturn.js';

export const STRATEGY_NAMES = ['bending', 'lateral-force', 'lateral-shift'];

const MINUS = '\u2212';

/** A number for people: fixed digits, a real minus sign, "–" for none. */
export function fmt(x, digits, unit = '') {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  const t = s.startsWith('-') && Number(s) !== 0 ? MINUS + s.slice(1) : s.replace(/^-/, '');
  return unit ? `${t} ${unit}` : t;
}

/** A short number: at most `digits` decimals, trailing zeros dropped (1, 0.4, 0.25). */
export function short(x, digits = 2) {
  return String(Number(x.toFixed(digits)));
}

/** Digits worth showing for a strategy's values (rad and cm need more than dyn). */
export function digitsFor(unit) {
  return unit === 'dyn' ? 0 : 2;
}

/**
 * A kind's strategies, named as the CLI's sweep labels them: "bending", a pair such as
 * "bending+lateral-force" (same signs), or an opposed pair such as
 * "lateral-force-vs-lateral-shift" (the second against the first). Null if it is none of these.
 */
export function parseKind(kind) {
  const opposed = kind.includes('-vs-');
  const names = kind.split(opposed ? '-vs-' : '+');
  const known = names.every((n) => STRATEGY_NAMES.includes(n));
  if (!known || !(names.length === 1 || (names.length === 2 && names[0] !== names[1]))) return null;
  return { names, pair: names.length === 2, opposed };
}

/**
 * The grid for a kind (see parseKind), a resolution n (n × n cells), an axial shift (cm), for
 * pairs s, and for another body than Table 1's its `body` (a bodies() row), as the
 * model plans it. `table` is the model's strategies(); each strategy's `max` is the body's.
 */
export function makeGrid({ kind, n, axialShift, s, body }, table) {
  const parsed = parseKind(kind);
  const strategies = parsed?.names.map((name) => table.find((t) => t.name === name));
  if (!parsed || strategies.some((x) => !x)) throw new Error(`unknown strategy or pair "${kind}"`);
  const request = { kind, n, axialShift, ...(parsed.pair ? { s } : {}), ...(body ? { mass: body.mass } : {}) };
  const plan = panelPlan(request);
  return {
    ...parsed, kind, n, axialShift, s: plan.s ?? null, request, body: body ?? null,
    strategies: strategies.map((st) => ({ ...st, max: Number(plan.maxima[st.name].toPrecision(6)) })),
    propulsion: plan.propulsion, intensity: plan.intensity, speedPerDyn: plan.speedPerDyn, cells: plan.columns,
  };
}

/** A cell's controls as the live model takes them (names as the CLI flags; positive = left). */
export function cellControls(grid, col, row) {
  const c = { propulsion: grid.propulsion[col], bending: 0, 'lateral-force': 0, 'lateral-shift': 0, 'axial-shift': grid.axialShift };
  return { ...c, ...grid.cells[col][row] };
}

/** The computed cells as the CSV `quadturn sweep` writes for the same grid (its identity line,
 * the header, rows in cell order); a complete grid merges like a sweep's file. */
export function toCsv(grid, results) {
  const rows = results.filter(Boolean).flatMap((column) => column.map((r) => r.row));
  return panelCsv(grid.request, rows);
}

/** "Lateral force", "Body bending + lateral force" or "Lateral force against lateral shift". */
export function kindTitle(grid) {
  const [a, b] = grid.strategies;
  if (!b) return a.title;
  return `${a.title} ${grid.opposed ? 'against' : '+'} ${b.title.toLowerCase()}`;
}

/** Which way a signed control or curvature turns: positive is left (the model's convention). */
export function side(x) {
  return x > 0 ? 'left' : x < 0 ? 'right' : '';
}

/** The y axis: the strategy's magnitude in its unit, or t for a pair. */
export function intensityLabel(grid) {
  const a = grid.strategies[0];
  return grid.pair ? 't (share of both maxima)' : `${a.title.toLowerCase()} (${a.unit})`;
}

/** One line saying what was run and how much of it stood up. */
export function describe(grid, results) {
  let computed = 0;
  let stable = 0;
  for (const column of results) {
    if (!column) continue;
    computed += column.length;
    stable += column.filter((r) => r.stable).length;
  }
  const total = grid.n * grid.n;
  // Each maximum as the strategy select shows it (the body's, to its unit's digits).
  const [a, b] = grid.strategies.map((st) => ({ ...st, max: short(st.max, digitsFor(st.unit)) }));
  const [p0, p1] = [grid.propulsion[0], grid.propulsion[grid.propulsion.length - 1]];
  let what = `${a.title}, 0 to ${a.max} ${a.unit}`;
  if (grid.opposed) {
    what = `${kindTitle(grid)} at s = ${short(grid.s)} (${a.title.toLowerCase()} = +t·s·${a.max} ${a.unit}, toward the left; `
      + `${b.title.toLowerCase()} = ${MINUS}t·(1−s)·${b.max} ${b.unit}, toward the right; curvature + left, ${MINUS} right)`;
  } else if (grid.pair) {
    what = `${kindTitle(grid)} at s = ${short(grid.s)} (${a.title.toLowerCase()} = t·s·${a.max} ${a.unit}, ${b.title.toLowerCase()} = t·(1−s)·${b.max} ${b.unit})`;
  }
  const speeds = `${fmt(p0 * grid.speedPerDyn, 1)}–${fmt(p1 * grid.speedPerDyn, 1)} cm/s`;
  const count = computed === total
    ? `${stable} of ${total} cells stable`
    : `${computed} of ${total} cells computed, ${stable} stable`;
  const on = grid.body ? ` on a body of ${grid.body.mass} g (Table 1's mouse scaled by the ${grid.body.rule} rule)` : '';
  return `${what}${on}; axial shift ${short(grid.axialShift)} cm; ${grid.n} × ${grid.n} grid, propulsion ${short(p0, 0)}–${short(p1, 0)} dyn (≈ ${speeds}); ${count}.`;
}

/** Why a stable cell is no steady turn (docs/MODEL.md point 13), in words. */
function whyNotSteady(r) {
  if (!r.gaitLocked) return 'its limbs do not step 1:1';
  if (!r.straightBaseline) return 'its straight walk at this speed is not a straight 1:1 walk';
  return 'its curvature wanders stride to stride';
}

/** A cell's controls in words: [propulsion, the strategies' magnitudes]. */
function controlParts(grid, col, row) {
  const c = cellControls(grid, col, row);
  // Opposed, each magnitude says its side too: the sign is the point of the configuration.
  const towards = (v) => (grid.opposed && side(v) ? ` ${side(v)}` : '');
  const magnitudes = grid.strategies.map((st) => `${st.title.toLowerCase()} ${fmt(c[st.name], digitsFor(st.unit), st.unit)}${towards(c[st.name])}`);
  return [`propulsion ${fmt(c.propulsion, 0, 'dyn')}`, grid.pair ? `t ${fmt(grid.intensity[row], 3)} (${magnitudes.join(', ')})` : magnitudes[0]];
}

/** What a loaded cell sets: "propulsion 1058 dyn · lateral force 222 dyn". */
export function controlsText(grid, col, row) {
  return controlParts(grid, col, row).join(' · ');
}

/** The readout for one cell: its parameters and what the model did there. */
export function cellText(grid, col, row, result) {
  const [propulsion, magnitudes] = controlParts(grid, col, row);
  const parts = [propulsion];
  if (result?.stable && Number.isFinite(result.speed)) parts.push(`speed ${fmt(result.speed, 2, 'cm/s')} (measured)`);
  else parts.push(`speed ≈ ${fmt(grid.propulsion[col] * grid.speedPerDyn, 1, 'cm/s')} (${Number(grid.speedPerDyn.toPrecision(3))} × propulsion)`);
  parts.push(magnitudes);
  if (!result) {
    parts.push('curvature not computed yet');
  } else if (result.stable && result.steady) {
    const k = result.curvature;
    const radius = Number.isFinite(k) && Math.abs(k) > 1e-3 ? `, radius ${fmt(1 / Math.abs(k), 1, 'cm')}` : '';
    // No side for a curvature that shows as 0.0000.
    const turn = Number.isFinite(k) && Number(k.toFixed(4)) !== 0 ? ` (${side(k)} turn)` : '';
    parts.push(`curvature ${fmt(k, 4, '1/cm')}${turn}${radius}`, 'a steady turn');
  } else if (result.stable) {
    // Its mean curvature is no turn's: said as measured, with no side and no radius.
    parts.push(`mean curvature ${fmt(result.curvature, 4, '1/cm')}`, `stood, but no steady turn (${whyNotSteady(result)})`);
  } else {
    const why = (result.failure ?? 'unstable').replace(/_/g, ' ');
    const when = Number.isFinite(result.failureTime) ? ` at t = ${fmt(result.failureTime, 1, 's')}` : '';
    parts.push('curvature –', `fell: ${why}${when}`);
  }
  return parts.join(' · ');
}
