// The figures view: the paper's grids (propulsion × intensity, one strategy, a pair, or a pair
// against each other with a signed curvature) computed in Web Workers, drawn as a curvature
// heatmap that fills in column by column. Pointing at a cell (or moving to it with the arrow
// keys) reads it out; a click or Enter loads it into the live model with its signs; the
// computed cells export as CSV and the panel as PNG. The same panels run on other bodies than
// Table 1's mouse (bodies(): the mouse scaled by mass, docs/SCALING.md), in their own units.

import init, { strategies as strategyTable, bodies as bodyTable, panelPlan } from '../../pkg/quadturn.js';
import { makeGrid, parseKind, cellControls, cellText, controlsText, describe, toCsv, short, digitsFor, strategyWords, bodyWords } from './sweep-grid.js';
import { SweepPool } from './sweep-pool.js';
import { errorWords } from '../controls/labels.js';
import { pageI18n } from '../i18n/i18n.js';
import { Heatmap, curvatureRange, render, SHARED_SCALE, BAND_EDGES } from './heatmap.js';

const $ = (id) => document.getElementById(id);

// The page's model instance (shared with main.js: init() returns the one instance) for the
// strategies, the bodies and the panels' plans; the sweeps run in the workers' own instances.
const i18n = await pageI18n();
const ready = init().then(() => ({ table: strategyTable(), bodies: bodyTable() }));
const MOUSE = 'mouse';

const heatmap = new Heatmap($('fig-heatmap'));
const state = {
  grid: null,
  results: [],
  done: 0, // cells
  t0: 0,
  elapsed: 0, // s, when finished or stopped
  run: 0, // the current run's number; results of older runs are dropped
  running: false,
  pool: null,
  workers: 0,
  hover: null, // the cell under the pointer
  cursor: null, // the keyboard's cell
};

const contrast = () => document.documentElement.classList.contains('contrast');

/** While a sweep runs, the live model holds (main.js listens), so the workers get the cores. */
function announceSweep(running) {
  document.dispatchEvent(new CustomEvent('quadturn-sweep', { detail: { running } }));
}

/** Everything that shows the computed cells, brought up to date: the progress while running,
 * the caption, the buttons, the cell read out and the heatmap. */
function refresh() {
  $('fig-progress').value = state.done;
  if (state.running) status('fig.status.progress', { done: state.done, total: state.grid.n * state.grid.n, time: i18n.qty(seconds(), 1, 's') }, false);
  showCaption();
  buttons();
  const shown = state.hover ?? state.cursor;
  if (shown) showCell(shown);
  draw();
}

/** While a sweep runs, the page's drawing (the map, and the frames the browser makes of it)
 * takes time from the workers' cores: refreshed at most every REFRESH_MS, in a frame. */
const REFRESH_MS = 200;
let refreshPending = false;
let refreshed = -Infinity;
function refreshSoon() {
  if (refreshPending) return;
  refreshPending = true;
  setTimeout(() => requestAnimationFrame(() => {
    refreshPending = false;
    refreshed = performance.now();
    refresh();
  }), Math.max(0, refreshed + REFRESH_MS - performance.now()));
}

/** The sweep workers, started and warmed when the Figures screen is first shown (or on the
 * first Compute), and kept across runs; #screen-figures says how they are (data-pool: warming,
 * ready or failed; data-workers). A pool whose worker failed is replaced by a new one. */
function warmPool() {
  if (!state.pool || state.pool.closed) state.pool = new SweepPool();
  const pool = state.pool;
  const screen = $('screen-figures');
  screen.dataset.workers = String(pool.size);
  screen.dataset.pool = 'warming';
  pool.warm().then(
    () => { if (state.pool === pool) screen.dataset.pool = 'ready'; },
    () => { if (state.pool === pool) screen.dataset.pool = 'failed'; },
  );
  return pool;
}

/** The colour scale now: shared by every panel of the body (SHARED_SCALE turns per body length)
 * unless the form asks for the panel's own. */
function range() {
  const shared = state.grid && !$('fig-own-scale').checked ? SHARED_SCALE / state.grid.length : null;
  return curvatureRange(state.results, state.grid?.opposed, shared);
}

function draw() {
  const highlight = state.hover ?? (document.activeElement === heatmap.canvas ? state.cursor : null);
  heatmap.draw({
    grid: state.grid,
    results: state.results,
    range: range(),
    highlight,
    contrast: contrast(),
    placeholder: i18n.t('fig.placeholder'),
    i18n,
  });
}

/** The visible status line (the message `key` with `args`); `announce` also tells screen
 * readers (progress would be too chatty). */
function status(key, args = {}, announce = true) {
  const text = i18n.t(key, args);
  $('fig-status').textContent = text;
  if (announce) $('fig-announce').textContent = text;
}

/** The colour scale in words, for the caption. */
function scaleText() {
  const r = range();
  if (!r) return '';
  const span = i18n.t(r.diverging ? 'fig.span.signed' : 'fig.span', { low: i18n.num(-r.hi, 2), high: i18n.num(r.hi, 2, { sign: r.diverging }) });
  if (!r.shared) return i18n.t('fig.scale.own', { span });
  return i18n.t('fig.scale.shared', { span, widened: r.widened ? 'yes' : 'no' });
}

/** The dashed lines in words: the paper's bands' edges (for another body, at the mouse's
 * Froude number). */
function bandsText() {
  const g = state.grid;
  const [low, high] = g.bandEdges.map((v) => i18n.num(v, 1, { trim: true }));
  return i18n.t(g.body ? 'fig.bands.body' : 'fig.bands', { low, high });
}

function showCaption() {
  // Sentences one after the other, as the locale writes them (a space, or none in Chinese).
  const text = state.grid ? [describe(i18n, state.grid, state.results), scaleText(), bandsText()].filter(Boolean)
    .reduce((first, then) => i18n.t('common.sentences', { first, then })) : '';
  $('fig-caption').textContent = text;
  $('fig-heatmap').setAttribute('aria-label', state.grid ? i18n.t('fig.heatmap', { text }) : i18n.t('fig.heatmapEmpty'));
}

function showCell(cell) {
  $('fig-hover').textContent = cell && state.grid
    ? cellText(i18n, state.grid, cell.col, cell.row, state.results[cell.col]?.[cell.row])
    : i18n.t('fig.noCell');
}

function buttons() {
  $('fig-cancel').disabled = !state.running;
  $('fig-csv').disabled = state.done === 0;
  $('fig-png').disabled = !state.grid;
}

const seconds = () => (performance.now() - state.t0) / 1000;

/** An error of a form field, in words already (`words`). */
const fieldError = (field, words) => Object.assign(new Error(words), { field, words });

/** The form's values, checked (the model checks the axial shift for the body when it plans the
 * panel); throws naming the field. */
function readForm(bodies) {
  const kind = $('fig-kind').value;
  const n = Number($('fig-resolution').value);
  const body = bodies.find((b) => b.id === $('fig-body').value);
  const axialText = $('fig-axial-shift').value.trim();
  const axialShift = axialText === '' ? NaN : Number(axialText);
  if (!Number.isFinite(axialShift)) throw fieldError('fig-axial-shift', i18n.t('fig.error.axial', { max: i18n.num(Number($('fig-axial-shift').max), 3, { trim: true }) }));
  let s = null;
  if (parseKind(kind)?.pair) {
    const sText = $('fig-s').value.trim();
    s = sText === '' ? NaN : Number(sText);
    if (!(s >= 0 && s <= 1)) throw fieldError('fig-s', i18n.t('fig.error.s'));
  }
  // Table 1's mouse is the panels' default body: its requests (and CSV) are the CLI's own.
  return { kind, n, axialShift, s, ...(body && body.id !== MOUSE ? { body } : {}) };
}

async function compute() {
  let grid;
  let mouse;
  for (const id of ['fig-axial-shift', 'fig-s']) $(id).removeAttribute('aria-invalid');
  try {
    const { table, bodies } = await ready;
    mouse = bodies.find((b) => b.id === MOUSE).body;
    try {
      grid = makeGrid(readForm(bodies), table);
    } catch (e) {
      // The model's own check of the axial shift for this body names the parameter.
      throw e.field || !String(e.message ?? e).includes('axial-shift') ? e : Object.assign(new Error(e.message ?? String(e)), { field: 'fig-axial-shift' });
    }
  } catch (e) {
    status('fig.status.error', { why: e.words ?? errorWords(i18n, e.message ?? e) });
    if (e.field) {
      $(e.field).setAttribute('aria-invalid', 'true');
      $(e.field).focus();
    }
    return;
  }
  // The body's length, for the shared scale; the paper's band edges, for another body at the
  // same Froude number as the mouse's (docs/MODEL.md point 14).
  const body = grid.body?.body ?? mouse;
  grid.length = body.length;
  grid.bandEdges = BAND_EDGES.map((v) => (grid.body ? Number((v * Math.sqrt(body.height / mouse.height)).toFixed(1)) : v));
  stop();
  const run = ++state.run;
  Object.assign(state, { grid, results: new Array(grid.n), done: 0, t0: performance.now(), running: true, hover: null });
  if (state.cursor && (state.cursor.col >= grid.n || state.cursor.row >= grid.n)) state.cursor = null;
  const pool = warmPool();
  state.workers = Math.min(pool.size, grid.n);
  const total = grid.n * grid.n;
  $('fig-progress').max = total;
  $('fig-progress').value = 0;
  status('fig.status.start', { total, workers: state.workers });
  announceSweep(true);
  buttons();
  showCaption();
  showCell(null);
  draw();
  try {
    await pool.run(grid.request, grid.n, (col, results) => {
      if (run !== state.run) return;
      state.results[col] = results;
      state.done += results.length;
      refreshSoon();
    });
    if (run !== state.run) return;
    state.elapsed = seconds();
    status('fig.status.done', { total, time: i18n.qty(state.elapsed, 1, 's'), workers: state.workers });
  } catch (e) {
    if (run !== state.run) return; // stopped by Cancel or by a new run, which say so themselves
    state.elapsed = seconds();
    warmPool(); // the workers that were computing are replaced (or, if one failed, the pool)
    const where = Number.isInteger(e.col) ? i18n.t('fig.status.column', { n: e.col + 1, propulsion: i18n.qty(grid.propulsion[e.col], 0, 'dyn') }) : '';
    status('fig.status.failed', { where, why: errorWords(i18n, e.message ?? e), done: state.done, total });
  } finally {
    if (run === state.run) {
      state.running = false;
      announceSweep(false);
      refresh();
    }
  }
}

/** End a running sweep: the workers computing it are replaced by warm ones, the columns already
 * done are kept. */
function stop() {
  if (!state.running) return false;
  state.run++;
  state.pool?.cancel();
  warmPool();
  state.running = false;
  announceSweep(false);
  state.elapsed = seconds();
  buttons();
  return true;
}

function cancel() {
  const hadFocus = document.activeElement === $('fig-cancel');
  if (!stop()) return;
  const total = state.grid.n * state.grid.n;
  status('fig.status.cancelled', { done: state.done, total, time: i18n.qty(state.elapsed, 1, 's') });
  if (hadFocus) $('fig-run').focus(); // the Cancel button is disabled now
}

/** What the figure says of a cell before anyone watches it: that it fell, or made no steady
 * turn; '' for a steady turn. */
function warning(r) {
  if (!r) return i18n.t('fig.warn.notComputed');
  if (!r.stable) {
    const timed = Number.isFinite(r.failureTime);
    return i18n.t('fig.warn.fell', { timed: timed ? 'yes' : 'no', time: timed ? i18n.qty(r.failureTime, 1, 's') : '' });
  }
  if (!r.steady) return i18n.t('fig.warn.unsteady');
  return '';
}
let loadedWarning = '';

/** What the live model took for a loaded cell, on the sliders' steps (from main.js). */
document.addEventListener('quadturn-loaded', (e) => {
  if (!state.grid) return;
  const c = e.detail;
  const parts = [
    i18n.t('fig.propulsion', { value: i18n.qty(c.propulsion, 0, 'dyn') }),
    ...state.grid.strategies.map((st) => i18n.t('fig.magnitude', { strategy: strategyWords(i18n, st, true), value: i18n.qty(c[st.name], digitsFor(st.unit), st.unit), side: 'none' })),
  ];
  $('fig-loaded').textContent = i18n.t('fig.loadedSteps', { warning: loadedWarning, controls: parts.join(' · ') });
});

/** Load a cell's parameters into the live model (main.js listens). */
function load(cell) {
  if (!state.grid || !cell) return;
  if (state.grid.body) {
    // The live model walks Table 1's mouse only: another body's cell is read, not loaded.
    $('fig-loaded').textContent = i18n.t('fig.notLoaded', { mass: i18n.qty(state.grid.body.mass, 0, 'g') });
    $('fig-watch').hidden = true;
    return;
  }
  const detail = cellControls(state.grid, cell.col, cell.row);
  const r = state.results[cell.col]?.[cell.row];
  loadedWarning = warning(r);
  $('fig-loaded').textContent = i18n.t('fig.loaded', { warning: loadedWarning, controls: controlsText(i18n, state.grid, cell.col, cell.row) });
  // main.js answers with 'quadturn-loaded' and what the sliders took (they snap to their steps).
  document.dispatchEvent(new CustomEvent('quadturn-load', { detail }));
  $('fig-watch').textContent = i18n.t(!r || r.steady ? 'fig.watch' : r.stable ? 'fig.watchUnsteady' : 'fig.watchFall');
  $('fig-watch').hidden = false;
}

function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000); // after the browser has started the download
}

/** "quadturn-sweep" for Table 1's mouse, "quadturn-sweep-cat" for another body. */
const fileStem = () => `quadturn-sweep${state.grid?.body ? `-${state.grid.body.id}` : ''}`;

function exportCsv() {
  if (!state.grid || !state.done) return;
  download(new Blob([toCsv(state.grid, state.results)], { type: 'text/csv' }), `${fileStem()}.csv`);
}

/** Lines of at most `width` px, broken at spaces. */
function wrap(ctx, text, width) {
  const lines = [];
  let line = '';
  for (const word of text.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (line && ctx.measureText(next).width > width) {
      lines.push(line);
      line = word;
    } else {
      line = next;
    }
  }
  if (line) lines.push(line);
  return lines;
}

/** The panel as on screen (without the highlight) with the caption under it, as a PNG. */
function exportPng() {
  if (!state.grid) return;
  const src = heatmap.canvas;
  const dpr = window.devicePixelRatio || 1;
  const w = src.width / dpr;
  const h = src.height / dpr;
  const c = document.createElement('canvas');
  const ctx = c.getContext('2d');
  const font = contrast() ? 18 : 14;
  ctx.font = `${font}px system-ui, sans-serif`;
  const caption = i18n.t('fig.pngCaption', { describe: describe(i18n, state.grid, state.results) });
  const lines = wrap(ctx, caption, w - 24);
  const extra = Math.ceil(lines.length * font * 1.35 + 14);
  c.width = Math.round(w * dpr);
  c.height = Math.round((h + extra) * dpr);
  const view = { grid: state.grid, results: state.results, range: range(), highlight: null, contrast: contrast(), i18n };
  render(ctx, w, h + extra, dpr, { ...view, grid: null, placeholder: '' }); // the background all over
  render(ctx, w, h, dpr, view);
  ctx.font = `${font}px system-ui, sans-serif`;
  ctx.fillStyle = getComputedStyle(document.documentElement).color;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  lines.forEach((line, i) => ctx.fillText(line, 12, h + 6 + i * font * 1.35));
  c.toBlob((blob) => {
    if (blob) download(blob, `${fileStem()}.png`);
    else status('fig.status.png');
  }, 'image/png');
}

// Controls.
function kindChanged() {
  const pair = Boolean(parseKind($('fig-kind').value)?.pair);
  $('fig-s-field').hidden = !pair;
  $('fig-s').disabled = !pair;
}
$('fig-kind').addEventListener('change', kindChanged);
$('fig-own-scale').addEventListener('change', () => {
  showCaption();
  draw();
});
kindChanged();

// The body: the axial shift keeps its share of the limb's reach D, the strategies' ranges and
// the hints follow the body's maxima.
// The axial shift as a share of the shown body's D, from what was typed (or the markup's): a
// body change shows it in the new body's cm without rounding the rounded value again.
let shownBody = null;
let axialShare = null;
$('fig-axial-shift').addEventListener('input', () => {
  axialShare = shownBody ? Number($('fig-axial-shift').value) / shownBody.body.maxDisplacement : null;
});
function bodyChanged(bodies, table) {
  const body = bodies.find((b) => b.id === $('fig-body').value) ?? bodies.find((b) => b.id === MOUSE);
  const mouse = bodies.find((b) => b.id === MOUSE);
  const reach = body.body.maxDisplacement / mouse.body.maxDisplacement;
  const input = $('fig-axial-shift');
  if (!shownBody || axialShare === null) axialShare = Number(input.value) / (shownBody ?? mouse).body.maxDisplacement;
  if (shownBody && Number.isFinite(axialShare)) input.value = short(axialShare * body.body.maxDisplacement);
  shownBody = body;
  input.max = short(2 * reach);
  input.step = short(0.05 * reach, 3);
  const { maxima } = panelPlan({ kind: 'bending', n: 2, axialShift: 0, ...(body.id !== MOUSE ? { mass: body.mass } : {}) });
  for (const option of $('fig-kind').querySelectorAll('optgroup:first-child option')) {
    const st = table.find((t) => t.name === option.value);
    option.textContent = i18n.t('fig.kind.option', { strategy: strategyWords(i18n, st), max: i18n.qty(maxima[st.name], digitsFor(st.unit), st.unit, { trim: true }) });
  }
  const mouseBody = body.id === MOUSE;
  $('fig-axial-hint').textContent = mouseBody
    ? i18n.t('fig.axialHint')
    : i18n.t('fig.axialHint.body', { force: i18n.qty(reach, 2, 'cm', { trim: true }), shift: i18n.qty(0.4 * reach, 2, 'cm', { trim: true }) });
  $('fig-body-hint').hidden = mouseBody;
  $('fig-keys').textContent = i18n.t(mouseBody ? 'fig.keys' : 'fig.keys.body');
  const b = body.body;
  $('fig-body-hint').textContent = mouseBody ? '' : i18n.t('fig.bodyHint', {
    mass: i18n.qty(body.mass, 0, 'g'), rule: i18n.t(`fig.rule.${body.rule === 'allometric' ? 'allometric' : 'other'}`),
    L: i18n.num(b.length, 1, { trim: true }), H: i18n.num(b.height, 1, { trim: true }), h: i18n.qty(b.halfWidth, 1, 'cm', { trim: true }),
  });
}
ready.then(({ bodies, table }) => {
  const select = $('fig-body');
  select.replaceChildren(...bodies.map((b) => new Option(bodyWords(i18n, b), b.id, b.id === MOUSE, b.id === MOUSE)));
  select.addEventListener('change', () => bodyChanged(bodies, table));
  bodyChanged(bodies, table);
  // Reset all (main.js): the form as the markup has it (Table 1's mouse), nothing computed, so
  // that the next class does not meet the last one's cat-sized panel.
  document.addEventListener('quadturn-reset-all', () => {
    stop();
    $('fig-form').reset();
    shownBody = null; // the markup's axial shift is in the mouse's cm already
    axialShare = null;
    kindChanged();
    bodyChanged(bodies, table);
    for (const id of ['fig-axial-shift', 'fig-s']) $(id).removeAttribute('aria-invalid');
    Object.assign(state, { grid: null, results: [], done: 0, hover: null, cursor: null });
    $('fig-loaded').textContent = '';
    $('fig-watch').hidden = true;
    loadedWarning = '';
    status('fig.status.notRun', {}, false);
    showCaption();
    showCell(null);
    buttons();
    draw();
  });
}, () => {});
$('fig-form').addEventListener('submit', (e) => {
  e.preventDefault();
  compute();
});
$('fig-cancel').addEventListener('click', cancel);
$('fig-csv').addEventListener('click', exportCsv);
$('fig-png').addEventListener('click', exportPng);
// The cell loaded, see it walk: the page switches screens (main.js listens).
$('fig-watch').addEventListener('click', () => document.dispatchEvent(new CustomEvent('quadturn-screen', { detail: 'walk' })));

// Pointer: hover reads a cell, a click loads it.
const canvas = heatmap.canvas;
canvas.addEventListener('pointermove', (e) => {
  const cell = heatmap.cellAt(e.clientX, e.clientY);
  if (cell?.col === state.hover?.col && cell?.row === state.hover?.row) return;
  state.hover = cell;
  showCell(cell ?? state.cursor);
  draw();
});
// Off the map the readout keeps the chosen cell (clicked or the keyboard's): a readout that
// emptied would move the buttons under it between a press and its release.
canvas.addEventListener('pointerleave', () => {
  state.hover = null;
  showCell(state.cursor);
  draw();
});
canvas.addEventListener('click', (e) => {
  // The cell a mouse points at is the one read out and highlighted: that one is loaded, even
  // when the click lands a hair across its edge. A tap has no hover: the cell under it.
  const at = heatmap.cellAt(e.clientX, e.clientY);
  const cell = (e.pointerType !== 'touch' && state.hover) || at;
  if (!cell || !at) return;
  // A tap has no hover before it, and its focus chose the first cell: show the one tapped.
  state.cursor = cell;
  showCell(cell);
  draw();
  load(cell);
});

// Keyboard: arrows move the highlighted cell, Enter loads it.
const MOVES = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowDown: [0, -1], ArrowUp: [0, 1] };
canvas.addEventListener('keydown', (e) => {
  if (!state.grid || e.ctrlKey || e.metaKey || e.altKey) return;
  const n = state.grid.n;
  if (MOVES[e.key]) {
    e.preventDefault();
    const [dc, dr] = MOVES[e.key];
    const c = state.cursor ?? { col: 0, row: 0 };
    state.cursor = { col: Math.min(n - 1, Math.max(0, c.col + dc)), row: Math.min(n - 1, Math.max(0, c.row + dr)) };
    state.hover = null;
    showCell(state.cursor);
    draw();
  } else if (e.key === 'Enter') {
    e.preventDefault();
    load(state.cursor ?? { col: 0, row: 0 });
  }
});
canvas.addEventListener('focus', () => {
  if (!state.grid) return;
  state.cursor ??= { col: 0, row: 0 };
  if (!state.hover) showCell(state.cursor);
  draw();
});
canvas.addEventListener('blur', () => {
  if (!state.hover) showCell(state.cursor);
  draw();
});

// Redraw on resize and when the projector (high-contrast) mode changes the root's class.
new ResizeObserver(() => draw()).observe(canvas);
new MutationObserver(() => draw()).observe(document.documentElement, { attributes: true, attributeFilter: ['class'] });

showCell(null);
showCaption();
buttons();
draw();
// The workers are warmed when the screen is first shown, not before: a visit that never comes
// here spends nothing on them.
const shown = new MutationObserver(() => {
  if ($('screen-figures').hidden) return;
  shown.disconnect();
  if (!state.pool) warmPool();
});
shown.observe($('screen-figures'), { attributes: true, attributeFilter: ['hidden'] });
if (!$('screen-figures').hidden) {
  shown.disconnect();
  warmPool();
}
ready.then(
  () => status('fig.status.notRun'),
  (e) => status('fig.status.noModel', { why: String(e.message ?? e) }),
);
