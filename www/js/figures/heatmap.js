// The figures' heatmap: one cell per run, coloured by curvature where the model turned steadily
// (viridis; for opposed strategies, whose net turn goes either way, a diverging map white at 0),
// grey with a dot where it stood but made no steady turn, hatched where it fell, empty where not
// computed yet; speed and intensity axes (with the paper's 5 and 15 cm/s band edges marked at
// any width), a colour bar, and one highlighted cell. The colour scale is one for every panel of
// a body unless a panel's own is asked for, and comes from steady turns only. Drawn in CSS
// pixels on a devicePixelRatio-sized canvas; the same function draws the PNG export.

import { fitCanvas } from '../play/canvas.js';
import { PALETTE } from '../play/draw.js';
import { viridis, diverging, rgb } from './colormap.js';
import { intensityLabel } from './sweep-grid.js';

const LOOK = {
  normal: { font: 14, fell: '#ffffff', hatch: '#555555', hatchWidth: 1.5, highlight: '#e07800', halo: '#ffffff', unsteady: '#c8c8cc', dot: '#1d1d1f', band: '#1d1d1f' },
  contrast: { font: 18, fell: '#3a3a3a', hatch: '#ffffff', hatchWidth: 2, highlight: '#00e5ff', halo: '#000000', unsteady: '#6e6e6e', dot: '#ffffff', band: '#ffffff' },
};
/** The shared colour scale: 0 to this many turns per body length (curvature x L): 0.5 /cm for
 * Table 1's mouse (L = 10 cm), above every steady turn of the regenerated figures (checked by
 * tests/e2e/claims.test.mjs against docs/figures/maxima.csv) and of the bodies of
 * docs/SCALING.md (4.0 /L at most), with room for a coarse grid's unconfirmed cells. A steady
 * cell beyond it widens the scale, and the caption says so: a colour is never clamped. */
export const SHARED_SCALE = 5;
/** The paper's speed bands' edges (cm/s, Table 1's mouse): bending best below 5, lateral force
 * from 5 to 15, lateral shift above 15. */
export const BAND_EDGES = [5, 15];
const HATCH_GAP = 7; // CSS px between hatch lines
const BAR_STEPS = 96;

/** Ticks at round multiples of 1, 2 or 5 × 10^k, about `count` of them, within [lo, hi]. */
export function niceTicks(lo, hi, count) {
  if (!(hi > lo)) return { step: 1, ticks: [lo] };
  const raw = (hi - lo) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((x) => x >= raw * 0.999);
  const ticks = [];
  for (let k = Math.ceil(lo / step - 1e-9); k <= Math.floor(hi / step + 1e-9); k++) ticks.push(k * step);
  return { step, ticks };
}

/** The decimals a tick of this step needs. */
const tickDigits = (step) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));

/** A tick's number, the locale's way, with the step's decimals (and a + above 0 if signed). */
function tickText(i18n, v, step, signed = false) {
  return i18n.num(v, tickDigits(step), { sign: signed });
}

/** Is this cell a steady turn with a curvature (the one kind drawn in colour)? */
const coloured = (r) => r.stable && r.steady && Number.isFinite(r.curvature);

/**
 * The colour scale of the steady cells' curvature, or null before any: [min(0, lowest),
 * max(0, highest)] (viridis), or with `diverging`, ±the largest magnitude so that white is
 * exactly 0. With `shared` (1/cm, the body's SHARED_SCALE / L) the scale is [0, shared] or
 * ±shared, widened (`widened: true`) where a steady cell lies beyond it.
 */
export function curvatureRange(results, diverging = false, shared = null) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const column of results) {
    for (const r of column ?? []) {
      if (!coloured(r)) continue;
      lo = Math.min(lo, r.curvature);
      hi = Math.max(hi, r.curvature);
    }
  }
  if (hi === -Infinity && !shared) return null;
  const own = hi !== -Infinity;
  if (diverging) {
    const m = Math.max(own ? Math.max(Math.abs(lo), Math.abs(hi)) : 0, shared ?? 1e-3);
    return { lo: -m, hi: m, diverging: true, shared: Boolean(shared), widened: Boolean(shared) && m > shared };
  }
  // A straight cell's curvature of a few 1e-6 /cm below 0 is no reason to move the scale's 0.
  const below = own && lo < -0.005 * (shared ?? Math.abs(hi)) ? lo : 0;
  lo = Math.min(0, below);
  hi = Math.max(0, own ? hi : 0, shared ?? 0);
  if (hi - lo < 1e-6) hi = lo + 1e-3;
  return { lo, hi, diverging: false, shared: Boolean(shared), widened: Boolean(shared) && (hi > shared || lo < 0) };
}

/** The colour of curvature k on a range from curvatureRange. */
export function curvatureColour(k, range) {
  return range.diverging ? diverging(k / range.hi) : viridis((k - range.lo) / (range.hi - range.lo));
}

/**
 * Draw the panel on ctx over w × h CSS px (dpr device px each). view: {grid, results, range,
 * highlight: {col, row} | null, contrast, placeholder, i18n (the words, js/i18n)}. Returns the
 * plot area {x, y, w, h, n} in CSS px and the speed ticks labelled, or null when there is no
 * grid.
 */
export function render(ctx, w, h, dpr, view) {
  const P = view.contrast ? PALETTE.contrast : PALETTE.normal;
  const L = view.contrast ? LOOK.contrast : LOOK.normal;
  const f = L.font;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = P.bg;
  ctx.fillRect(0, 0, w, h);
  ctx.font = `${f}px system-ui, sans-serif`;
  ctx.fillStyle = P.text;
  ctx.strokeStyle = P.text;
  ctx.textBaseline = 'middle';
  const grid = view.grid;
  if (!grid) {
    ctx.textAlign = 'center';
    ctx.fillText(view.placeholder ?? '', w / 2, h / 2);
    return null;
  }
  const { n } = grid;
  const range = view.range;

  // Margins from the labels they must hold.
  const top = Math.round(f * 0.9);
  const bottom = Math.round(f * 3.4 + 12);
  const ph = Math.max(20, h - top - bottom);
  const yMax = grid.intensity[n - 1];
  const yTicks = niceTicks(0, yMax, Math.max(2, Math.min(8, Math.round(ph / (f * 4)))));
  const i18n = view.i18n;
  const yLabels = yTicks.ticks.map((v) => tickText(i18n, v, yTicks.step));
  const yLabelW = Math.max(...yLabels.map((s) => ctx.measureText(s).width));
  const left = Math.ceil(6 + f * 1.3 + 8 + yLabelW + 8);
  const barH = Math.max(20, ph - f * 3.4);
  const cTicks = range ? niceTicks(range.lo, range.hi, Math.max(2, Math.min(8, Math.round(barH / (f * 3))))) : null;
  const signed = Boolean(grid.opposed); // the net turn goes either way: signs on the bar
  const cLabels = cTicks ? cTicks.ticks.map((v) => tickText(i18n, v, cTicks.step, signed)) : [];
  const words = { fell: i18n.t('fig.key.fell'), unsteady: i18n.t('fig.key.unsteady') };
  const cLabelW = Math.max(ctx.measureText(words.fell).width, ctx.measureText(words.unsteady).width, ...cLabels.map((s) => ctx.measureText(s).width));
  const barW = 16;
  const right = Math.ceil(18 + barW + 8 + cLabelW + 10 + f * 1.3);
  const pw = Math.max(20, w - left - right);
  const cw = pw / n;
  const ch = ph / n;
  const snap = (v) => Math.round(v * dpr) / dpr; // cell edges on device pixels: no seams
  const cellRect = (col, row) => {
    const x0 = snap(left + col * cw);
    const y0 = snap(top + ph - (row + 1) * ch);
    return [x0, y0, snap(left + (col + 1) * cw) - x0, snap(top + ph - row * ch) - y0];
  };

  // Cells: colour for steady turns, grey for runs that stood without one (one pixel per cell,
  // scaled up unsmoothed: cheap enough to redraw at every column), a hatch for falls, nothing
  // for cells not computed yet.
  const image = new ImageData(n, n);
  const fell = new Path2D();
  let anyFell = false;
  const grey = [1, 3, 5].map((i) => parseInt(L.unsteady.slice(i, i + 2), 16));
  for (let col = 0; col < n; col++) {
    const column = view.results[col];
    if (!column) continue;
    column.forEach((r, row) => {
      if (coloured(r) || r.stable) {
        const [red, green, blue] = coloured(r) ? curvatureColour(r.curvature, range) : grey;
        image.data.set([red, green, blue, 255], ((n - 1 - row) * n + col) * 4);
      } else {
        fell.rect(...cellRect(col, row));
        anyFell = true;
      }
    });
  }
  const cells = new OffscreenCanvas(n, n);
  cells.getContext('2d').putImageData(image, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(cells, snap(left), snap(top), snap(left + pw) - snap(left), snap(top + ph) - snap(top));
  if (anyFell) hatch(ctx, fell, L, dpr);
  // A dot on the grey cells that stood but are no steady turn (not gait-locked, or wandering):
  // the figures count none of them (docs/MODEL.md point 13).
  const dot = Math.max(1.5, Math.min(cw, ch) * 0.18);
  ctx.fillStyle = L.dot;
  for (let col = 0; col < n; col++) {
    (view.results[col] ?? []).forEach((r, row) => {
      if (!r.stable || coloured(r)) return;
      const [x, y, cwPx, chPx] = cellRect(col, row);
      ctx.beginPath();
      ctx.arc(x + cwPx / 2, y + chPx / 2, dot, 0, 2 * Math.PI);
      ctx.fill();
    });
  }
  ctx.lineWidth = 1;
  ctx.strokeStyle = P.text;
  ctx.strokeRect(snap(left) - 0.5, snap(top) - 0.5, snap(pw) + 1, snap(ph) + 1);

  // x: speed ticks (cm/s) placed by propulsion, as speed ≈ speedPerDyn × propulsion (0.0297 for
  // Table 1's mouse).
  const p0 = grid.propulsion[0];
  const dp = (grid.propulsion[n - 1] - p0) / (n - 1);
  const xOf = (p) => left + ((p - p0) / dp + 0.5) * cw;
  const vLo = Math.max(0, (p0 - dp / 2) * grid.speedPerDyn);
  const vHi = (grid.propulsion[n - 1] + dp / 2) * grid.speedPerDyn;
  const xTicks = niceTicks(vLo, vHi, Math.max(2, Math.min(10, Math.round(pw / (f * 6)))));
  // The paper's band edges, at any width: dashed lines across the map, and their ticks first;
  // the round ticks where their labels do not run into them.
  const edges = (grid.bandEdges ?? []).filter((v) => v > vLo && v < vHi);
  const labelW = (v, step) => ctx.measureText(tickText(i18n, v, step)).width;
  const placed = edges.map((v) => ({ v, x: snap(xOf(v / grid.speedPerDyn)), step: Number.isInteger(v) ? 1 : 0.1 }));
  for (const v of xTicks.ticks) {
    const x = snap(xOf(v / grid.speedPerDyn));
    if (x < left - 0.5 || x > left + pw + 0.5) continue;
    const w = labelW(v, xTicks.step);
    if (placed.some((p) => Math.abs(p.x - x) < (w + labelW(p.v, p.step)) / 2 + f * 0.6)) continue;
    placed.push({ v, x, step: xTicks.step });
  }
  ctx.save();
  ctx.strokeStyle = L.band;
  ctx.globalAlpha = 0.7;
  ctx.setLineDash([5, 4]);
  ctx.lineWidth = 1.5;
  for (const v of edges) {
    const x = snap(xOf(v / grid.speedPerDyn));
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, top + ph);
    ctx.stroke();
  }
  ctx.restore();
  ctx.fillStyle = P.text;
  ctx.textAlign = 'center';
  for (const p of placed) {
    ctx.fillRect(p.x - 0.5, top + ph, 1, 6);
    ctx.fillText(tickText(i18n, p.v, p.step), p.x, top + ph + 8 + f * 0.6);
  }
  // An axis's title centred on its axis, moved inside the canvas where a language's is longer.
  const centred = (text, at, length) => {
    const half = ctx.measureText(text).width / 2 + 4;
    return half * 2 >= length ? length / 2 : Math.min(Math.max(at, half), length - half);
  };
  const speedTitle = i18n.t('fig.axis.speed', { perDyn: i18n.num(Number(grid.speedPerDyn.toPrecision(3)), 6, { trim: true }) });
  ctx.fillText(speedTitle, centred(speedTitle, left + pw / 2, w), top + ph + 12 + f * 2.1);

  // y: intensity in the strategy's unit, or t.
  const dy = yMax / (n - 1);
  const yOf = (v) => top + ph - (v / dy + 0.5) * ch;
  ctx.textAlign = 'right';
  yTicks.ticks.forEach((v, i) => {
    const y = snap(yOf(v));
    ctx.fillRect(left - 6, y - 0.5, 6, 1);
    ctx.fillText(yLabels[i], left - 8, y);
  });
  ctx.save();
  ctx.translate(6 + f * 0.6, top + ph / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textAlign = 'center';
  ctx.fillText(intensityLabel(i18n, grid), 0, 0);
  ctx.restore();

  // The colour bar, and the key for cells where the model fell.
  const bx = left + pw + 18;
  for (let i = 0; i < BAR_STEPS; i++) {
    const f = (i + 0.5) / BAR_STEPS;
    ctx.fillStyle = rgb(signed ? diverging(2 * f - 1) : viridis(f));
    const y0 = snap(top + barH * (1 - (i + 1) / BAR_STEPS));
    ctx.fillRect(bx, y0, barW, snap(top + barH * (1 - i / BAR_STEPS)) - y0);
  }
  ctx.strokeStyle = P.text;
  ctx.strokeRect(bx - 0.5, snap(top) - 0.5, barW + 1, snap(barH) + 1);
  ctx.fillStyle = P.text;
  ctx.textAlign = 'left';
  if (cTicks) {
    cTicks.ticks.forEach((v, i) => {
      const y = snap(top + barH * (1 - (v - range.lo) / (range.hi - range.lo)));
      ctx.fillRect(bx + barW, y - 0.5, 5, 1);
      ctx.fillText(cLabels[i], bx + barW + 8, y);
    });
  } else {
    ctx.fillText('–', bx + barW + 8, top + barH / 2);
  }
  const ky = top + barH + f * 1.0;
  const key = new Path2D();
  key.rect(bx, ky, barW, f * 1.2);
  hatch(ctx, key, L, dpr);
  ctx.strokeStyle = P.text;
  ctx.strokeRect(bx - 0.5, ky - 0.5, barW + 1, f * 1.2 + 1);
  ctx.fillStyle = P.text;
  ctx.fillText(words.fell, bx + barW + 8, ky + f * 0.6);
  ctx.fillStyle = L.unsteady;
  ctx.fillRect(bx, ky + f * 1.6, barW, f * 1.2);
  ctx.strokeRect(bx - 0.5, ky + f * 1.6 - 0.5, barW + 1, f * 1.2 + 1);
  ctx.fillStyle = L.dot;
  ctx.beginPath();
  ctx.arc(bx + barW / 2, ky + f * 2.2, Math.max(2, f * 0.22), 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = P.text;
  ctx.fillText(words.unsteady, bx + barW + 8, ky + f * 2.2);
  ctx.save();
  const curvatureTitle = i18n.t(signed ? 'fig.axis.signed' : 'fig.axis.curvature');
  ctx.translate(w - 6 - f * 0.6, centred(curvatureTitle, top + barH / 2, h));
  ctx.rotate(Math.PI / 2);
  ctx.textAlign = 'center';
  ctx.fillText(curvatureTitle, 0, 0);
  ctx.restore();

  // The highlighted cell: a thick ring with a halo, visible on any colour.
  if (view.highlight) {
    const [x, y, cwPx, chPx] = cellRect(view.highlight.col, view.highlight.row);
    ctx.lineWidth = 5;
    ctx.strokeStyle = L.halo;
    ctx.strokeRect(x - 1.5, y - 1.5, cwPx + 3, chPx + 3);
    ctx.lineWidth = 3;
    ctx.strokeStyle = L.highlight;
    ctx.strokeRect(x - 1.5, y - 1.5, cwPx + 3, chPx + 3);
    ctx.lineWidth = 1;
  }
  return { x: left, y: top, w: pw, h: ph, n, ticks: placed.map((p) => p.v.toFixed(tickDigits(p.step))).sort((a, b) => a - b) };
}

const patterns = new WeakMap(); // ctx -> {key, pattern}

/** The fallen-cell look: a flat fill crossed by diagonal lines, as a tile in device pixels. */
function hatchPattern(ctx, L, dpr) {
  const key = `${L.fell}/${L.hatch}/${dpr}`;
  const cached = patterns.get(ctx);
  if (cached?.key === key) return cached.pattern;
  const g = Math.max(4, Math.round(HATCH_GAP * dpr));
  const tile = new OffscreenCanvas(g, g);
  const t = tile.getContext('2d');
  t.fillStyle = L.fell;
  t.fillRect(0, 0, g, g);
  t.strokeStyle = L.hatch;
  t.lineWidth = L.hatchWidth * dpr;
  t.beginPath();
  for (const o of [-g, 0, g]) { // the diagonal and its neighbours' corners: the tile repeats seamlessly
    t.moveTo(o, g);
    t.lineTo(o + g, 0);
  }
  t.stroke();
  const pattern = ctx.createPattern(tile, 'repeat');
  pattern.setTransform(new DOMMatrix().scale(1 / dpr));
  patterns.set(ctx, { key, pattern });
  return pattern;
}

/** Fill `path` with the fallen-cell look (a pattern fill: cheap for many cells, unlike a clip). */
function hatch(ctx, path, L, dpr) {
  ctx.fillStyle = hatchPattern(ctx, L, dpr);
  ctx.fill(path);
}

export class Heatmap {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.plot = null;
  }

  /** Redraw at the canvas's current size; records the plot area for cellAt (and for tests). */
  draw(view) {
    const dpr = fitCanvas(this.canvas);
    const { width: w, height: h } = this.canvas;
    this.plot = render(this.ctx, w / dpr, h / dpr, dpr, view);
    const p = this.plot;
    this.canvas.dataset.plot = p ? [p.x, p.y, p.w, p.h].map((v) => v.toFixed(1)).join(' ') : '';
    this.canvas.dataset.ticks = p ? p.ticks.join(' ') : '';
  }

  /** The cell {col, row} under a pointer at client coordinates, or null. */
  cellAt(clientX, clientY) {
    const p = this.plot;
    if (!p) return null;
    const r = this.canvas.getBoundingClientRect();
    const x = clientX - r.left - this.canvas.clientLeft - p.x;
    const y = clientY - r.top - this.canvas.clientTop - p.y;
    if (x < 0 || y < 0 || x >= p.w || y >= p.h) return null;
    return { col: Math.min(p.n - 1, Math.floor((x / p.w) * p.n)), row: Math.min(p.n - 1, Math.floor(((p.h - y) / p.h) * p.n)) };
  }
}
