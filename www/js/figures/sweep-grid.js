// The paper's sweep grids: propulsion (x) against one strategy's intensity, or a pair's t (y),
// with the pair's signs alike (the paper's Fig. 9) or opposed (antagonistic configurations). The
// grid itself is the model's (panelPlan: the cells of `quadturn figures`' panels, index for
// index), computed column by column (panelColumn: cells that share propulsion and axial shift,
// one warm-up each); its CSV is the CLI's (panelCsv). Here: texts that say what a grid and a
// cell are, in the words of an I18n (js/i18n) and its numbers.

import { panelPlan, panelCsv } from '../../pkg/quadturn.js';

export const STRATEGY_NAMES = ['bending', 'lateral-force', 'lateral-shift'];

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

/** A strategy's name (strategy.NAME.title, Title case, or .inline, inside a sentence); the
 * model's title where the tables lack it. */
export function strategyWords(i18n, st, inline = false) {
  const key = STRATEGY_WORDS[st.name]?.[inline ? 1 : 0];
  return key ? i18n.t(key) : st.title;
}
const STRATEGY_WORDS = Object.fromEntries(STRATEGY_NAMES.map((n) => [n, [`strategy.${n}.title`, `strategy.${n}.inline`]]));

/** "Lateral force", "Body bending + lateral force" or "Lateral force against lateral shift". */
export function kindTitle(i18n, grid) {
  const [a, b] = grid.strategies;
  if (!b) return strategyWords(i18n, a);
  return i18n.t('fig.kindTitle', { first: strategyWords(i18n, a), second: strategyWords(i18n, b, true), opposed: grid.opposed ? 'yes' : 'no' });
}

/** Which way a signed control or curvature turns: positive is left (the model's convention). */
export function side(x) {
  return x > 0 ? 'left' : x < 0 ? 'right' : 'none';
}

/** The y axis: the strategy's magnitude in its unit, or t for a pair. */
export function intensityLabel(i18n, grid) {
  const a = grid.strategies[0];
  return grid.pair ? i18n.t('fig.axis.t') : i18n.t('fig.axis.intensity', { strategy: strategyWords(i18n, a, true), unit: a.unit });
}

/** A body's name (body.ID), the model's where the tables lack it. */
export function bodyWords(i18n, body) {
  const key = BODY_WORDS[body.id];
  return key && i18n.has(key) ? i18n.t(key) : body.name;
}
const BODY_WORDS = Object.fromEntries(['shrew', 'mouse', 'rat', 'guinea-pig', 'cat'].map((id) => [id, `body.${id}`]));

/** One line saying what was run and how much of it stood up. */
export function describe(i18n, grid, results) {
  let computed = 0;
  let stable = 0;
  for (const column of results) {
    if (!column) continue;
    computed += column.length;
    stable += column.filter((r) => r.stable).length;
  }
  const total = grid.n * grid.n;
  // Each maximum as the strategy select shows it (the body's, to its unit's digits).
  const [a, b] = grid.strategies.map((st) => ({ ...st, max: i18n.num(st.max, digitsFor(st.unit), { trim: true }) }));
  const [p0, p1] = [grid.propulsion[0], grid.propulsion[grid.propulsion.length - 1]];
  const args = {
    title: kindTitle(i18n, grid), s: i18n.num(grid.s ?? NaN, 2, { trim: true }),
    first: strategyWords(i18n, a), a: strategyWords(i18n, a, true), aMax: `${a.max} ${a.unit}`,
  };
  if (b) Object.assign(args, { b: strategyWords(i18n, b, true), bMax: `${b.max} ${b.unit}` });
  const what = i18n.t(grid.opposed ? 'fig.what.opposed' : grid.pair ? 'fig.what.pair' : 'fig.what.one', args);
  const on = grid.body ? i18n.t('fig.on', { mass: i18n.qty(grid.body.mass, 0, 'g'), rule: i18n.t(`fig.rule.${grid.body.rule === 'allometric' ? 'allometric' : 'other'}`) }) : '';
  return i18n.t('fig.describe', {
    what, on,
    axialShift: i18n.qty(grid.axialShift, 2, 'cm', { trim: true }),
    n: grid.n,
    p0: i18n.num(p0, 0), p1: i18n.qty(p1, 0, 'dyn'),
    v0: i18n.num(p0 * grid.speedPerDyn, 1), v1: i18n.qty(p1 * grid.speedPerDyn, 1, 'cm/s'),
    count: i18n.t(computed === total ? 'fig.count.all' : 'fig.count.some', { stable, computed, total }),
  });
}

/** Why a stable cell is no steady turn (docs/MODEL.md point 13), in words. */
function whyNotSteady(i18n, r) {
  if (!r.gaitLocked) return i18n.t('fig.why.notLocked');
  if (!r.straightBaseline) return i18n.t('fig.why.baseline');
  return i18n.t('fig.why.wandering');
}

/** A cell's controls in words: [propulsion, the strategies' magnitudes]. */
function controlParts(i18n, grid, col, row) {
  const c = cellControls(grid, col, row);
  // Opposed, each magnitude says its side too: the sign is the point of the configuration.
  const magnitudes = grid.strategies.map((st) => i18n.t('fig.magnitude', {
    strategy: strategyWords(i18n, st, true), value: i18n.qty(c[st.name], digitsFor(st.unit), st.unit), side: grid.opposed ? side(c[st.name]) : 'none',
  }));
  const propulsion = i18n.t('fig.propulsion', { value: i18n.qty(c.propulsion, 0, 'dyn') });
  return [propulsion, grid.pair ? i18n.t('fig.pairMagnitudes', { t: i18n.num(grid.intensity[row], 3), magnitudes: i18n.list(magnitudes) }) : magnitudes[0]];
}

/** What a loaded cell sets: "propulsion 1058 dyn · lateral force 222 dyn". */
export function controlsText(i18n, grid, col, row) {
  return controlParts(i18n, grid, col, row).join(' · ');
}

/** The readout for one cell: its parameters and what the model did there. */
export function cellText(i18n, grid, col, row, result) {
  const [propulsion, magnitudes] = controlParts(i18n, grid, col, row);
  const parts = [propulsion];
  if (result?.stable && Number.isFinite(result.speed)) parts.push(i18n.t('fig.cell.speed', { speed: i18n.qty(result.speed, 2, 'cm/s') }));
  else parts.push(i18n.t('fig.cell.speedEstimate', { speed: i18n.qty(grid.propulsion[col] * grid.speedPerDyn, 1, 'cm/s'), perDyn: i18n.num(Number(grid.speedPerDyn.toPrecision(3)), 6, { trim: true }) }));
  parts.push(magnitudes);
  if (!result) {
    parts.push(i18n.t('fig.cell.notComputed'));
  } else if (result.stable && result.steady) {
    const k = result.curvature;
    const radius = Number.isFinite(k) && Math.abs(k) > 1e-3 ? i18n.qty(1 / Math.abs(k), 1, 'cm') : null;
    // No side for a curvature that shows as 0.0000.
    const turn = Number.isFinite(k) && Number(k.toFixed(4)) !== 0 ? side(k) : 'none';
    parts.push(i18n.t('fig.cell.curvature', { curvature: i18n.qty(k, 4, '1/cm'), turn, radius: radius ?? '', hasRadius: radius ? 'yes' : 'no' }), i18n.t('fig.cell.steady'));
  } else if (result.stable) {
    // Its mean curvature is no turn's: said as measured, with no side and no radius.
    parts.push(i18n.t('fig.cell.mean', { curvature: i18n.qty(result.curvature, 4, '1/cm') }), i18n.t('fig.cell.unsteady', { why: whyNotSteady(i18n, result) }));
  } else {
    const known = ['support_lost', 'total_load_lost', 'com_too_low', 'degenerate_support', 'non_finite'].includes(result.failure);
    const why = known ? i18n.t(`fall.${result.failure}`) : i18n.t('fall.unknown');
    const when = Number.isFinite(result.failureTime) ? i18n.qty(result.failureTime, 1, 's') : null;
    parts.push(i18n.t('fig.cell.noCurvature'), i18n.t('fig.cell.fell', { why, when: when ?? '', timed: when ? 'yes' : 'no' }));
  }
  return parts.join(' · ');
}
