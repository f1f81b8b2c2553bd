// Drawing the main canvas, in cm: grid and scale bar, the course of a goal (path, arena, goal
// marker), the animals (the live model and, when there is one, its ghost, each drawn by
// draw-animal.js in its own style) and the push arrow while a drag is under way.

import { fitCanvas } from './canvas.js';
import { drawBody, drawTrace } from './draw-animal.js';
import { arrow, haloLabel, label, polyline } from './shapes.js';

const VIEW_SPAN = 20; // cm shown across the shorter side when following the animal
const FOLLOW_MARGIN = 26; // cm kept around both animals when following the model and its ghost: a body length and a label each side
const SPAN_EASE = 0.02; // share of the difference a following view's span shrinks by per frame
const PROPULSION_ARROW = 2.5; // cm: a force of F0 is drawn this long
const MARGIN = 12; // cm kept around the COMs and the course in the whole-walk view: a body and its label
const GHOST_ALPHA = 0.45;

export const PALETTE = {
  normal: {
    bg: '#ffffff', grid: '#e6e6ee', text: '#1d1d1f', body: '#303036', trace: '#7a4fbf',
    support: 'rgba(31, 95, 191, 0.20)', supportEdge: '#1f5fbf', com: '#c0392b',
    limbs: { LF: '#d35400', RF: '#16a085', LH: '#8e44ad', RH: '#2c6fbb' },
    force: '#c0392b', lateral: '#0b7a3e', pendulum: '#e67e22', shifted: '#1f5fbf',
    course: '#5a5a66', arena: '#9a9aa6', goal: '#0b7a3e', push: '#d6006f', ghost: '#5a5a66',
    // The controller's configurations along the trace (tag 1, 2, ...): the Okabe-Ito colours
    // that hold up on white, distinguishable with the common colour-vision deficiencies.
    tags: ['#d55e00', '#0072b2', '#009e73', '#cc79a7', '#e69f00', '#56b4e9', '#000000', '#8c510a'],
    line: 1, paw: 0.45,
  },
  contrast: {
    bg: '#000000', grid: '#2e2e2e', text: '#ffffff', body: '#ffffff', trace: '#ff66ff',
    support: 'rgba(255, 225, 77, 0.28)', supportEdge: '#ffe14d', com: '#ff5544',
    limbs: { LF: '#ffb000', RF: '#00e5a0', LH: '#ff66ff', RH: '#4db8ff' },
    force: '#ff5544', lateral: '#66ff66', pendulum: '#ffb000', shifted: '#00e5ff',
    course: '#d0d0d0', arena: '#8a8a8a', goal: '#66ff66', push: '#b4ff00', ghost: '#c8c8c8',
    tags: ['#ff8c42', '#4db8ff', '#66ff66', '#ffe14d', '#ff5c8a', '#00e5ff', '#ffffff', '#c9a0ff'],
    line: 2.2, paw: 0.55,
  },
};

/** The trace colour for configuration `tag` (0: no controller, the plain trace colour). */
export function tagColour(tag, contrast) {
  const P = contrast ? PALETTE.contrast : PALETTE.normal;
  return tag === 0 ? P.trace : P.tags[(tag - 1) % P.tags.length];
}

export class Renderer {
  /** @param canvas the view; @param layout frameLayout(); @param i18n the words on the view */
  constructor(canvas, layout, i18n) {
    this.canvas = canvas;
    this.i18n = i18n;
    this.ctx = canvas.getContext('2d');
    this.L = layout;
    this.options = { follow: true, forces: false, loads: false, contrast: false, propulsion: 330, inset: { top: 0, bottom: 0 } };
    this.fixedView = null;
    this.followSpan = VIEW_SPAN; // cm: grows at once to keep a ghost in sight, shrinks slowly
    this.last = null; // the transform of the last drawing, for mapping pointer positions
  }

  set(options) {
    Object.assign(this.options, options);
    if ('follow' in options && !this.options.follow) this.fixedView = null;
  }

  resetView() {
    this.fixedView = null;
    this.followSpan = VIEW_SPAN;
  }

  /**
   * World-to-canvas transform: follow the COM (and a ghost: both in sight, the span growing at
   * once and shrinking slowly), or fit everything in `bounds` (the whole walk, the ghost, the
   * course) in a fixed world view that grows and never shrinks (no jitter). Either way in the
   * part of the canvas that `inset` (CSS px at the top and bottom) leaves free.
   */
  transform(f, bounds, ghost, dpr) {
    const { width: w } = this.canvas;
    const top = this.options.inset.top * dpr;
    const h = Math.max(1, this.canvas.height - top - this.options.inset.bottom * dpr);
    const L = this.L;
    let cx = f[L.x];
    let cy = f[L.y];
    let span = VIEW_SPAN;
    if (this.options.follow && ghost) {
      const [gx, gy] = [ghost[L.x], ghost[L.y]];
      cx = (cx + gx) / 2;
      cy = (cy + gy) / 2;
      const need = Math.max(VIEW_SPAN, (Math.abs(gx - f[L.x]) + FOLLOW_MARGIN) * Math.min(w, h) / w, (Math.abs(gy - f[L.y]) + FOLLOW_MARGIN) * Math.min(w, h) / h);
      this.followSpan = need > this.followSpan ? need : this.followSpan - SPAN_EASE * (this.followSpan - need);
      span = this.followSpan;
    } else if (!this.options.follow) {
      const v = this.fixedView ?? { ...bounds };
      v.minX = Math.min(v.minX, bounds.minX); v.maxX = Math.max(v.maxX, bounds.maxX);
      v.minY = Math.min(v.minY, bounds.minY); v.maxY = Math.max(v.maxY, bounds.maxY);
      this.fixedView = v;
      cx = (v.minX + v.maxX) / 2;
      cy = (v.minY + v.maxY) / 2;
      span = Math.max(VIEW_SPAN, (v.maxX - v.minX + 2 * MARGIN) * Math.min(w, h) / w, (v.maxY - v.minY + 2 * MARGIN) * Math.min(w, h) / h);
    }
    const scale = Math.min(w, h) / span; // px per cm
    return { scale, ox: w / 2 - cx * scale, oy: top + h / 2 + cy * scale };
  }

  /** Canvas CSS px of world (x, y) in the last drawing, or null. */
  toCss(x, y) {
    if (!this.last) return null;
    const { T, dpr } = this.last;
    return { x: (T.ox + x * T.scale) / dpr, y: (T.oy - y * T.scale) / dpr };
  }

  /** World cm under a pointer at (clientX, clientY), through the last drawing's transform. */
  toWorld(clientX, clientY) {
    if (!this.last) return null;
    const { T, dpr } = this.last;
    const r = this.canvas.getBoundingClientRect();
    const cx = (clientX - r.left - this.canvas.clientLeft) * dpr;
    const cy = (clientY - r.top - this.canvas.clientTop) * dpr;
    return { x: (cx - T.ox) / T.scale, y: (T.oy - cy) / T.scale };
  }

  /** Canvas CSS pixels per world cm in the last drawing. */
  cssPerCm() {
    return this.last ? this.last.T.scale / this.last.dpr : null;
  }

  /**
   * Draw a scene: { main: {frame, trace}, ghost: null | {frame, trace, label},
   * course: null | {points, arena, goal}, drag: null | {x0, y0, x1, y1 (client px), label} }.
   */
  draw(scene) {
    const dpr = fitCanvas(this.canvas);
    const ctx = this.ctx;
    const o = this.options;
    const P = o.contrast ? PALETTE.contrast : PALETTE.normal;
    const L = this.L;
    const { width: w, height: h } = this.canvas;
    const { main, ghost, course } = scene;
    const T = this.transform(main.frame, o.follow ? null : sceneBounds(L, scene), ghost?.frame ?? null, dpr);
    this.last = { T, dpr };
    const V = {
      X: (x) => T.ox + x * T.scale,
      Y: (y) => T.oy - y * T.scale,
      scale: T.scale, px: dpr * P.line, dpr, L,
    };

    ctx.fillStyle = P.bg;
    ctx.fillRect(0, 0, w, h);
    this.grid(ctx, T, P, w, h);
    if (course) this.course(ctx, V, P, course);

    const mainStyle = {
      P, contrast: o.contrast, alpha: 1, limbLabels: true, forces: o.forces, loads: o.loads, i18n: this.i18n,
      perDyn: PROPULSION_ARROW / o.propulsion, label: ghost ? this.i18n.t('view.model') : null,
      traceStyle: (tag) => (tag === 0
        ? { colour: P.trace, dash: [6, 4], width: 2 }
        : { colour: tagColour(tag, o.contrast), dash: [], width: 3 }),
    };
    const ghostStyle = ghost && {
      P, contrast: o.contrast, alpha: GHOST_ALPHA, limbLabels: false, forces: false, loads: false,
      perDyn: mainStyle.perDyn, label: ghost.label, labelSide: -1,
      traceStyle: () => ({ colour: P.ghost, dash: [2, 3], width: 2.5 }),
    };
    // Both traces under both bodies, the ghost under the model.
    if (ghost) drawTrace(ctx, V, ghost.frame, ghost.trace, ghostStyle);
    drawTrace(ctx, V, main.frame, main.trace, mainStyle);
    if (ghost) drawBody(ctx, V, ghost.frame, ghostStyle);
    drawBody(ctx, V, main.frame, mainStyle);

    if (scene.drag) this.drag(ctx, P, scene.drag, dpr);
    this.scaleBar(ctx, T, P, w, h, dpr);
    // Where the ghost is drawn (CSS px), for those who check it stays in sight.
    this.canvas.dataset.ghost = ghost ? [V.X(ghost.frame[L.x]) / dpr, V.Y(ghost.frame[L.y]) / dpr].map((v) => v.toFixed(1)).join(' ') : '';
  }

  /** The course: arena walls, the path to follow (dashed) and the goal (a ringed cross). */
  course(ctx, V, P, c) {
    const { X, Y, px } = V;
    ctx.save();
    if (c.arena) {
      ctx.strokeStyle = P.arena;
      ctx.lineWidth = 3 * px;
      polyline(ctx, c.arena, X, Y, true);
    }
    ctx.strokeStyle = P.course;
    ctx.lineWidth = 1.5 * px;
    ctx.setLineDash([10 * V.dpr, 6 * V.dpr]);
    polyline(ctx, c.points, X, Y);
    ctx.setLineDash([]);
    if (c.goal) {
      const gx = X(c.goal[0]), gy = Y(c.goal[1]);
      const r = Math.max(8 * V.dpr, 0.9 * V.scale);
      ctx.strokeStyle = P.goal;
      ctx.lineWidth = 3 * px;
      ctx.beginPath();
      ctx.arc(gx, gy, r, 0, 2 * Math.PI);
      ctx.moveTo(gx - 1.4 * r, gy); ctx.lineTo(gx + 1.4 * r, gy);
      ctx.moveTo(gx, gy - 1.4 * r); ctx.lineTo(gx, gy + 1.4 * r);
      ctx.stroke();
      haloLabel(ctx, this.i18n.t('view.goal'), gx + 1.5 * r, gy - 1.5 * r, P.goal, P.bg, V.dpr, this.options.contrast);
    }
    ctx.restore();
  }

  /** The push being dragged: an arrow from where the drag began to the pointer, with its impulse. */
  drag(ctx, P, d, dpr) {
    const r = this.canvas.getBoundingClientRect();
    const at = (x, y) => [(x - r.left - this.canvas.clientLeft) * dpr, (y - r.top - this.canvas.clientTop) * dpr];
    const [x0, y0] = at(d.x0, d.y0);
    const [x1, y1] = at(d.x1, d.y1);
    arrow(ctx, x0, y0, x1, y1, P.push, 4 * dpr * P.line);
    if (d.label) haloLabel(ctx, d.label, x1 + 8 * dpr, y1 - 8 * dpr, P.push, P.bg, dpr, this.options.contrast);
  }

  grid(ctx, T, P, w, h) {
    const step = 5; // cm
    const x0 = Math.floor(-T.ox / T.scale / step) * step;
    const x1 = (w - T.ox) / T.scale;
    const y0 = Math.floor((T.oy - h) / T.scale / step) * step;
    const y1 = T.oy / T.scale;
    ctx.strokeStyle = P.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = x0; x <= x1; x += step) {
      const sx = Math.round(T.ox + x * T.scale) + 0.5;
      ctx.moveTo(sx, 0);
      ctx.lineTo(sx, h);
    }
    for (let y = y0; y <= y1; y += step) {
      const sy = Math.round(T.oy - y * T.scale) + 0.5;
      ctx.moveTo(0, sy);
      ctx.lineTo(w, sy);
    }
    ctx.stroke();
  }

  scaleBar(ctx, T, P, w, h, dpr) {
    const cm = T.scale * 50 > w * 0.4 ? 5 : T.scale * 10 > w * 0.4 ? 1 : 10;
    const len = cm * T.scale;
    const x = 16 * dpr;
    const y = h - 18 * dpr;
    ctx.strokeStyle = P.text;
    ctx.lineWidth = 3 * dpr;
    ctx.beginPath();
    ctx.moveTo(x, y - 6 * dpr);
    ctx.lineTo(x, y);
    ctx.lineTo(x + len, y);
    ctx.lineTo(x + len, y - 6 * dpr);
    ctx.stroke();
    label(ctx, this.i18n.t('view.scale', { length: this.i18n.qty(cm, 0, 'cm'), grid: this.i18n.qty(5, 0, 'cm') }), x, y - 10 * dpr, P.text, dpr, this.options.contrast);
  }
}

/** Everything the whole-walk view must keep in sight: both animals, their traces, the course. */
function sceneBounds(L, scene) {
  const b = { minX: Infinity, maxX: -Infinity, minY: Infinity, maxY: -Infinity };
  const add = (x, y) => {
    if (x < b.minX) b.minX = x;
    if (x > b.maxX) b.maxX = x;
    if (y < b.minY) b.minY = y;
    if (y > b.maxY) b.maxY = y;
  };
  for (const a of [scene.main, scene.ghost]) {
    if (!a) continue;
    add(a.frame[L.x], a.frame[L.y]);
    for (let k = 0; k < a.trace.count; k++) add(a.trace.points[2 * k], a.trace.points[2 * k + 1]);
  }
  if (scene.course) {
    for (const [x, y] of scene.course.points) add(x, y);
    for (const [x, y] of scene.course.arena ?? []) add(x, y);
  }
  return b;
}
