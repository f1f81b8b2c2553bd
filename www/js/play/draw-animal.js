// One animal drawn from its frame buffer (see frameLayout()) in a given style: its COM trace,
// support polygon, body frame (bent when bending is on), paws, COM and optional force and load
// overlays. The page draws the live model and the ghost with it, each in its own style.
//
// `V` is the view: { X(x), Y(y) world cm -> canvas px, scale (px per cm), px (line unit),
// dpr, L (frame layout) }. `S` is the style: { P (palette), contrast, alpha, traceStyle(tag)
// -> {colour, dash, width}, limbLabels, forces, loads (with i18n, the words of the loads'
// labels), perDyn (cm of arrow per dyn), label, labelSide (+1 right of the head, -1 left) }.

import { arrow, diamond, haloLabel, label } from './shapes.js';

const LIMBS = ['LF', 'RF', 'LH', 'RH'];
const MAX_ARROW = 8; // cm

/** The COM trace, oldest point first, in runs of one configuration tag. */
export function drawTrace(ctx, V, f, trace, S) {
  if (trace.count < 2) return;
  const { X, Y, L } = V;
  ctx.save();
  ctx.globalAlpha = S.alpha;
  ctx.lineJoin = 'round';
  const start = (trace.head - trace.count + trace.capacity) % trace.capacity;
  let runTag = -1;
  const begin = (tag, x, y) => {
    const st = S.traceStyle(tag);
    ctx.strokeStyle = st.colour;
    ctx.lineWidth = st.width * V.px;
    ctx.setLineDash(st.dash.map((d) => d * V.dpr));
    ctx.beginPath();
    ctx.moveTo(x, y);
    runTag = tag;
  };
  for (let k = 0; k < trace.count; k++) {
    const i = (start + k) % trace.capacity;
    const x = X(trace.points[2 * i]);
    const y = Y(trace.points[2 * i + 1]);
    const tag = trace.tags ? trace.tags[i] : 0;
    if (k === 0) {
      begin(tag, x, y);
    } else if (tag !== runTag) {
      // End the old run on this point, so the coloured runs join without a gap.
      ctx.lineTo(x, y);
      ctx.stroke();
      begin(tag, x, y);
    } else {
      ctx.lineTo(x, y);
    }
  }
  ctx.lineTo(X(f[L.x]), Y(f[L.y]));
  ctx.stroke();
  ctx.restore();
}

/** Support polygon, body frame, head, paws, COM (and force and load overlays when asked). */
export function drawBody(ctx, V, f, S) {
  const { X, Y, L, px, dpr } = V;
  const P = S.P;
  const limb = (i, off) => L.limbs + i * L.limbStride + off;
  const force = (x, y, fx, fy, colour, width) => {
    const len = Math.hypot(fx, fy) * S.perDyn;
    const k = len > MAX_ARROW ? MAX_ARROW / len : 1;
    arrow(ctx, X(x), Y(y), X(x + fx * S.perDyn * k), Y(y + fy * S.perDyn * k), colour, width);
  };
  ctx.save();
  ctx.globalAlpha = S.alpha;

  // Support polygon of the stance paws.
  const n = f[L.supportCount];
  if (n >= 2) {
    ctx.beginPath();
    for (let k = 0; k < n; k++) {
      const x = X(f[L.support + 2 * k]);
      const y = Y(f[L.support + 2 * k + 1]);
      if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.closePath();
    ctx.fillStyle = P.support;
    if (n >= 3) ctx.fill();
    ctx.strokeStyle = P.supportEdge;
    ctx.lineWidth = 2 * px;
    ctx.stroke();
  }

  // Body frame: the spine (rear, apex, front) and the shoulder and hip girdles.
  ctx.strokeStyle = P.body;
  ctx.lineCap = 'round';
  ctx.lineWidth = 5 * px;
  ctx.beginPath();
  ctx.moveTo(X(f[L.spine]), Y(f[L.spine + 1]));
  ctx.lineTo(X(f[L.spine + 2]), Y(f[L.spine + 3]));
  ctx.lineTo(X(f[L.spine + 4]), Y(f[L.spine + 5]));
  ctx.stroke();
  ctx.lineWidth = 3 * px;
  for (const [a, b] of [[0, 1], [2, 3]]) {
    ctx.beginPath();
    ctx.moveTo(X(f[limb(a, L.target)]), Y(f[limb(a, L.target) + 1]));
    ctx.lineTo(X(f[limb(b, L.target)]), Y(f[limb(b, L.target) + 1]));
    ctx.stroke();
  }
  // Head: a chevron ahead of the shoulders marks the front.
  const fl = Math.hypot(f[L.spine + 4] - f[L.spine + 2], f[L.spine + 5] - f[L.spine + 3]) || 1;
  const ux = (f[L.spine + 4] - f[L.spine + 2]) / fl;
  const uy = (f[L.spine + 5] - f[L.spine + 3]) / fl;
  const hx = f[L.spine + 4], hy = f[L.spine + 5];
  ctx.beginPath();
  ctx.moveTo(X(hx + 1.2 * ux), Y(hy + 1.2 * uy));
  ctx.lineTo(X(hx - 0.5 * uy), Y(hy + 0.5 * ux));
  ctx.lineTo(X(hx + 0.5 * uy), Y(hy - 0.5 * ux));
  ctx.closePath();
  ctx.fillStyle = P.body;
  ctx.fill();

  // Paws: filled on the ground, open at the swing target; shifted touchdown points marked.
  const r = P.paw * V.scale;
  for (let i = 0; i < 4; i++) {
    const colour = P.limbs[LIMBS[i]];
    const stance = f[limb(i, L.phase)] === 1;
    const tx = f[limb(i, L.target)], ty = f[limb(i, L.target) + 1];
    const dx = f[limb(i, L.touchdown)], dy = f[limb(i, L.touchdown) + 1];
    if (Math.hypot(dx - tx, dy - ty) > 0.02) {
      ctx.strokeStyle = P.shifted;
      ctx.lineWidth = 2 * px;
      diamond(ctx, X(dx), Y(dy), 0.8 * r);
      ctx.beginPath();
      ctx.moveTo(X(tx), Y(ty));
      ctx.lineTo(X(dx), Y(dy));
      ctx.stroke();
    }
    // Leg: from the limb's girdle corner to its paw.
    const pxw = f[limb(i, L.paw)], pyw = f[limb(i, L.paw) + 1];
    ctx.strokeStyle = colour;
    ctx.lineWidth = 2.5 * px;
    if (stance) {
      ctx.beginPath();
      ctx.moveTo(X(tx), Y(ty));
      ctx.lineTo(X(pxw), Y(pyw));
      ctx.stroke();
    }
    ctx.beginPath();
    ctx.arc(X(pxw), Y(pyw), r, 0, 2 * Math.PI);
    if (stance) {
      ctx.fillStyle = colour;
      ctx.fill();
    }
    ctx.lineWidth = 2.5 * px;
    ctx.stroke();
    if (S.limbLabels) label(ctx, LIMBS[i], X(pxw) + 1.3 * r, Y(pyw) - 1.3 * r, colour, dpr, S.contrast);
    if (S.loads && stance) {
      const load = f[limb(i, L.load)];
      label(ctx, S.i18n.t('view.load', { load: S.i18n.num(load / 1000, 1) }), X(pxw) + 1.3 * r, Y(pyw) + 2.2 * r, P.text, dpr, S.contrast);
    }
    if (S.forces && stance) {
      // Propulsion (along the paw's displacement) and, on forelimbs, the lateral force.
      const lx = f[limb(i, L.lateral)], ly = f[limb(i, L.lateral) + 1];
      force(pxw, pyw, f[limb(i, L.force)] - lx, f[limb(i, L.force) + 1] - ly, P.force, 2.5 * px);
      if (lx !== 0 || ly !== 0) force(pxw, pyw, lx, ly, P.lateral, 2.5 * px);
    }
  }

  // COM, and the inverted-pendulum force in two-limb support.
  const cx = X(f[L.x]), cy = Y(f[L.y]);
  if (S.forces && (f[L.pendulum] !== 0 || f[L.pendulum + 1] !== 0)) {
    force(f[L.x], f[L.y], f[L.pendulum], f[L.pendulum + 1], P.pendulum, 3 * px);
  }
  ctx.fillStyle = P.com;
  ctx.strokeStyle = P.bg;
  ctx.lineWidth = 2 * px;
  ctx.beginPath();
  ctx.arc(cx, cy, 0.55 * V.scale, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.restore();

  // The name tag stays opaque, so a faded animal is still named clearly; the two animals put
  // theirs on opposite sides of the head, so that they do not cover each other side by side.
  if (S.label) {
    const side = S.labelSide ?? 1;
    ctx.save();
    ctx.textAlign = side > 0 ? 'left' : 'right';
    haloLabel(ctx, S.label, X(hx + 1.5 * ux) + side * 10 * dpr, Y(hy + 1.5 * uy) - 6 * dpr, P.text, P.bg, dpr, S.contrast);
    ctx.restore();
  }
}
