// Canvases drawn in device pixels, so lines and text stay crisp on high-DPI screens and projectors.

/** Size the canvas's buffer to its displayed size times devicePixelRatio; returns that ratio. */
export function fitCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}
