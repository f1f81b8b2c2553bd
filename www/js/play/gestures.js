// Pointer gestures on the main canvas, with pointer events so mouse, pen and touch all work:
// a tap (the pointer moves less than TAP_SLOP) or a drag (start and current point, in client
// pixels). What a tap or a drag does is the caller's business.

const TAP_SLOP = 5; // CSS px: a click that wobbles this little is still a click

/**
 * @param {HTMLCanvasElement} canvas
 * @param {object} on tap(x, y), drag({x0, y0, x1, y1}) while dragging, drop({x0, y0, x1, y1})
 *   at the end of a drag, cancel() when a drag is abandoned (pointer cancelled or Escape)
 */
export function bindGestures(canvas, on) {
  let active = null; // { id, x0, y0, x1, y1, dragging }

  const end = () => {
    if (active && canvas.hasPointerCapture?.(active.id)) canvas.releasePointerCapture(active.id);
    active = null;
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (active || (e.pointerType === 'mouse' && e.button !== 0)) return;
    active = { id: e.pointerId, x0: e.clientX, y0: e.clientY, x1: e.clientX, y1: e.clientY, dragging: false };
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!active || e.pointerId !== active.id) return;
    active.x1 = e.clientX;
    active.y1 = e.clientY;
    if (!active.dragging && Math.hypot(active.x1 - active.x0, active.y1 - active.y0) >= TAP_SLOP) active.dragging = true;
    if (active.dragging) on.drag({ ...active });
  });
  canvas.addEventListener('pointerup', (e) => {
    if (!active || e.pointerId !== active.id) return;
    active.x1 = e.clientX;
    active.y1 = e.clientY;
    const g = { ...active };
    end();
    if (g.dragging || Math.hypot(g.x1 - g.x0, g.y1 - g.y0) >= TAP_SLOP) on.drop(g);
    else on.tap(g.x0, g.y0);
  });
  canvas.addEventListener('pointercancel', (e) => {
    if (!active || e.pointerId !== active.id) return;
    const was = active.dragging;
    end();
    if (was) on.cancel();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && active) {
      const was = active.dragging;
      end();
      if (was) on.cancel();
    }
  });
}
