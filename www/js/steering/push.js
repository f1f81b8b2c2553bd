// Pushes: a horizontal impulse on the body, from a drag on the canvas (proportional to the
// drag in world cm, capped at the model's limit) or from the keyboard (a fixed push to the
// left or right of the body's heading), and the outcome: did the gait recover or fall.

import { errorWords } from '../controls/labels.js';

// g·cm/s of impulse per cm of drag: for the 25-g body, each cm of drag is 1 cm/s of velocity
// change. Walking at 10 cm/s, the model takes about 125 sideways and falls from about 150-300,
// so that range spans a few cm of drag; the limit (1000) is beyond the following view.
export const PUSH_PER_CM = 25;
// g·cm/s: a sideways shove that walking at 10 cm/s survives at any phase of the stride (slow
// walking, at 2-3 cm/s, falls from it about half the time).
export const BUTTON_PUSH = 100;
const WATCH = 2; // s of simulated time without a fall that count as recovered

/** The directions of a push relative to the heading (push.dir.NAME in the string tables). */
const DIRECTIONS = ['forward', 'left', 'backward', 'right'];

/** Where an impulse points relative to the heading `yaw` (rad): a DIRECTIONS name. */
function direction(jx, jy, yaw) {
  const a = Math.atan2(jy, jx) - yaw;
  const quarter = Math.round(a / (Math.PI / 2));
  return DIRECTIONS[((quarter % 4) + 4) % 4];
}

export class Pusher {
  /**
   * @param {object} o limit (g·cm/s, pushLimit()), mass (g), getSim() -> Simulation,
   *   pose() -> {t, yaw} of the live model now, status (element, role=status), i18n (words)
   */
  constructor(o) {
    Object.assign(this, o);
    this.pending = null; // { t, text } of the last push until its outcome is known
  }

  /** The impulse a drag gives, world frame: screen y grows downward, world y upward. */
  fromDrag(g, cssPerCm) {
    const dx = (g.x1 - g.x0) / cssPerCm;
    const dy = -(g.y1 - g.y0) / cssPerCm;
    let jx = PUSH_PER_CM * dx;
    let jy = PUSH_PER_CM * dy;
    const size = Math.hypot(jx, jy);
    const capped = size > this.limit;
    if (capped) {
      // Just inside the limit: scaled to exactly the limit, rounding may leave it a hair over.
      const k = (this.limit / size) * (1 - 1e-12);
      jx *= k;
      jy *= k;
    }
    return { jx, jy, size: Math.min(size, this.limit), capped };
  }

  /** A fixed push perpendicular to the heading: side = +1 left, -1 right. */
  sideways(side) {
    const { yaw } = this.pose();
    return { jx: -side * BUTTON_PUSH * Math.sin(yaw), jy: side * BUTTON_PUSH * Math.cos(yaw), size: BUTTON_PUSH, capped: false };
  }

  apply({ jx, jy, size, capped }) {
    const sim = this.getSim();
    if (sim.failed()) {
      this.say(this.i18n.t('push.fallen'));
      return;
    }
    try {
      sim.push(jx, jy);
    } catch (e) {
      this.say(this.i18n.t('push.refused', { why: errorWords(this.i18n, e.message ?? e) }));
      return;
    }
    const { t, yaw } = this.pose();
    const i18n = this.i18n;
    const text = i18n.t('push.done', {
      size: i18n.qty(size, 0, 'g·cm/s'), capped: capped ? 'yes' : 'no', dv: i18n.qty(size / this.mass, 1, 'cm/s'),
      direction: i18n.t(`push.dir.${direction(jx, jy, yaw)}`), time: i18n.qty(t, 2, 's'),
    });
    this.pending = { t, text };
    this.say(i18n.t('push.watching', { push: text }));
  }

  /** Follow the last push to its outcome (called with the model's readout, a few times a second). */
  update(r) {
    const p = this.pending;
    if (!p) return;
    if (r.failure && r.failure.time >= p.t) {
      this.say(this.i18n.t('push.fell', { push: p.text, later: this.i18n.qty(r.failure.time - p.t, 2, 's') }));
      this.pending = null;
    } else if (r.t < p.t) {
      this.pending = null; // reset before the outcome: there is none
      this.say('');
    } else if (r.t >= p.t + WATCH) {
      this.say(this.i18n.t('push.recovered', { push: p.text, watch: this.i18n.qty(WATCH, 0, 's') }));
      this.pending = null;
    }
  }

  say(text) {
    // Always in the page and only its text changes, so screen readers announce each outcome.
    this.status.textContent = text;
  }
}
