// Canvas primitives shared by the drawings: arrows, diamonds, text labels, polylines. All in
// canvas (device) pixels; the callers do the world-to-canvas mapping.

export function diamond(ctx, x, y, r) {
  ctx.beginPath();
  ctx.moveTo(x, y - r);
  ctx.lineTo(x + r, y);
  ctx.lineTo(x, y + r);
  ctx.lineTo(x - r, y);
  ctx.closePath();
  ctx.stroke();
}

export function arrow(ctx, x0, y0, x1, y1, colour, width) {
  const dx = x1 - x0, dy = y1 - y0;
  const len = Math.hypot(dx, dy);
  if (len < 2) return;
  const ux = dx / len, uy = dy / len;
  const head = Math.min(10 * width / 2.5, len * 0.4);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1 - ux * head * 0.8, y1 - uy * head * 0.8);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - ux * head - uy * head * 0.5, y1 - uy * head + ux * head * 0.5);
  ctx.lineTo(x1 - ux * head + uy * head * 0.5, y1 - uy * head - ux * head * 0.5);
  ctx.closePath();
  ctx.fill();
}

/** Text at a size readable on a projector in contrast mode. */
export function label(ctx, text, x, y, colour, dpr, contrast) {
  ctx.font = `${Math.round((contrast ? 17 : 13) * dpr)}px system-ui, sans-serif`;
  ctx.fillStyle = colour;
  ctx.fillText(text, x, y);
}

/** Text with a background-coloured halo, for labels drawn over busy parts of the view. */
export function haloLabel(ctx, text, x, y, colour, halo, dpr, contrast) {
  ctx.font = `${Math.round((contrast ? 17 : 13) * dpr)}px system-ui, sans-serif`;
  ctx.lineJoin = 'round';
  ctx.strokeStyle = halo;
  ctx.lineWidth = 4 * dpr;
  ctx.strokeText(text, x, y);
  ctx.fillStyle = colour;
  ctx.fillText(text, x, y);
}

/** Stroke the world points [[x, y], ...] as one path through X, Y. */
export function polyline(ctx, points, X, Y, closed = false) {
  if (points.length < 2) return;
  ctx.beginPath();
  points.forEach(([x, y], k) => (k === 0 ? ctx.moveTo(X(x), Y(y)) : ctx.lineTo(X(x), Y(y))));
  if (closed) ctx.closePath();
  ctx.stroke();
}
