// The scrolling footfall diagram: one row per limb (right hind, left hind, right fore, left fore
// from the top, as in the paper's Fig. 11, named RH, LH, RF, LF as everywhere on the page),
// stance black, swing in the limb's colour, over the last WINDOW seconds.

import { PALETTE } from './draw.js';
import { fitCanvas } from './canvas.js';

const WINDOW = 6; // s shown
const ROWS = ['RH', 'LH', 'RF', 'LF'];

export class Footfalls {
  /** @param canvas the strip; @param i18n the words (its seconds, the locale's numbers) */
  constructor(canvas, i18n) {
    this.canvas = canvas;
    this.i18n = i18n;
    this.ctx = canvas.getContext('2d');
    this.clear();
  }

  clear() {
    this.next = 0; // index of the next event to fetch from the model
    this.spans = { LF: [], RF: [], LH: [], RH: [] }; // [touchdown t, liftoff t or null]
  }

  /** Take the model's new footfall events. */
  update(sim) {
    for (const e of sim.footfalls(this.next)) {
      this.next = e.index + 1;
      const spans = this.spans[e.limb];
      if (e.touchdown) {
        spans.push([e.t, null]);
      } else if (spans.length && spans[spans.length - 1][1] === null) {
        spans[spans.length - 1][1] = e.t;
      } else {
        // Lifting off a stance that began before the record: it started at the run's start.
        spans.push([0, e.t]);
      }
      while (spans.length > 64) spans.shift();
    }
  }

  draw(now, contrast) {
    const dpr = fitCanvas(this.canvas);
    const { width: w, height: h } = this.canvas;
    const P = contrast ? PALETTE.contrast : PALETTE.normal;
    const ctx = this.ctx;
    const left = 34 * dpr;
    const bottom = 16 * dpr;
    const rowH = (h - bottom - 4 * dpr) / ROWS.length;
    const t0 = now - WINDOW;
    const X = (t) => left + ((t - t0) / WINDOW) * (w - left - 4 * dpr);
    ctx.fillStyle = P.bg;
    ctx.fillRect(0, 0, w, h);
    ctx.font = `${Math.round((contrast ? 15 : 12) * dpr)}px system-ui, sans-serif`;
    ROWS.forEach((limb, r) => {
      const y = 2 * dpr + r * rowH;
      ctx.fillStyle = P.limbs[limb]; // swing: the whole row, stance drawn over it
      ctx.fillRect(X(Math.max(t0, 0)), y + rowH * 0.15, X(now) - X(Math.max(t0, 0)), rowH * 0.7);
      ctx.fillStyle = contrast ? '#ffffff' : '#000000';
      for (const [a, b] of this.spans[limb]) {
        const end = b ?? now;
        if (end < t0) continue;
        ctx.fillRect(X(Math.max(a, t0)), y + rowH * 0.15, X(end) - X(Math.max(a, t0)), rowH * 0.7);
      }
      ctx.fillStyle = P.text;
      ctx.fillText(limb, 4 * dpr, y + rowH * 0.65);
    });
    // Time axis: a tick every second.
    ctx.fillStyle = P.text;
    for (let s = Math.ceil(t0); s <= now; s++) {
      if (s < 0) continue;
      ctx.fillRect(X(s), h - bottom, 1 * dpr, 4 * dpr);
      ctx.fillText(this.i18n.qty(s, 0, 's'), X(s) + 2 * dpr, h - 3 * dpr);
    }
  }
}
