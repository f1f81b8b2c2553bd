// The view's tools, with pointer events so mouse, pen and touch all work. By default the view
// takes no gesture at all: a swipe scrolls the page, a tap does nothing. A tool is chosen on
// purpose (a toggle button), and only then does a pointer act on the model:
//   'goal': a tap (the pointer moves less than TAP_SLOP) gives tap(x, y); a swipe still scrolls;
//   'push': a drag gives drag({x0, y0, x1, y1}) while it lasts and drop(...) at its end
//           (cancel() when abandoned: pointer cancelled or Escape); the view takes no scrolling.
// What a tap or a drag does is the caller's business.

const TAP_SLOP = 5; // CSS px: a click that wobbles this little is still a click

/**
 * @param {HTMLCanvasElement} canvas
 * @param {object} on tool() -> 'none' | 'goal' | 'push'; tap(x, y); drag(g); drop(g); cancel()
 */
export function bindTools(canvas, on) {
  let active = null; // { id, x0, y0, x1, y1, dragging, tool }

  const end = () => {
    if (active && canvas.hasPointerCapture?.(active.id)) canvas.releasePointerCapture(active.id);
    active = null;
  };

  canvas.addEventListener('pointerdown', (e) => {
    const tool = on.tool();
    if (tool === 'none' || active || (e.pointerType === 'mouse' && e.button !== 0)) return;
    active = { id: e.pointerId, x0: e.clientX, y0: e.clientY, x1: e.clientX, y1: e.clientY, dragging: false, tool };
    if (tool === 'push') {
      canvas.setPointerCapture(e.pointerId);
      e.preventDefault();
    }
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!active || e.pointerId !== active.id) return;
    active.x1 = e.clientX;
    active.y1 = e.clientY;
    if (!active.dragging && Math.hypot(active.x1 - active.x0, active.y1 - active.y0) >= TAP_SLOP) active.dragging = true;
    if (active.dragging && active.tool === 'push') on.drag({ ...active });
  });
  canvas.addEventListener('pointerup', (e) => {
    if (!active || e.pointerId !== active.id) return;
    active.x1 = e.clientX;
    active.y1 = e.clientY;
    const g = { ...active };
    end();
    const moved = g.dragging || Math.hypot(g.x1 - g.x0, g.y1 - g.y0) >= TAP_SLOP;
    if (g.tool === 'push' && moved) on.drop(g);
    else if (g.tool === 'goal' && !moved) on.tap(g.x0, g.y0);
  });
  // The browser took the pointer (a scroll, say): nothing happens.
  canvas.addEventListener('pointercancel', (e) => {
    if (!active || e.pointerId !== active.id) return;
    const was = active.dragging && active.tool === 'push';
    end();
    if (was) on.cancel();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && active) {
      const was = active.dragging && active.tool === 'push';
      end();
      if (was) on.cancel();
    }
  });
}
