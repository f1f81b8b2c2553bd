// The simulation loop: a fixed time step with an accumulator and a clamp, so the motion is the
// same at any display rate and a stalled tab does not make the model race to catch up.

const TICK = 0.01; // s of simulated time per model tick
const MAX_FRAME = 0.1; // s of wall time a single frame may account for
const SAMPLES = 120;

export class Loop {
  /**
   * @param {object} hooks advance(seconds) -> void, step(stride) -> void (a frame, or with
   *   `stride` one stride), render() -> void, onState(playing) -> void
   */
  constructor(hooks) {
    this.hooks = hooks;
    this.playing = true;
    this.held = false;
    this.speed = 1;
    this.acc = 0;
    this.last = null;
    this.modelMs = [];
    this.drawMs = [];
    this.stopped = false;
    this.scheduled = false;
    this.frame = this.frame.bind(this);
    this.schedule();
  }

  /** The next frame, unless one is asked for already. */
  schedule() {
    if (this.scheduled || this.stopped) return;
    this.scheduled = true;
    this.request = requestAnimationFrame(this.frame);
  }

  /** Stop for good: no more frames (the model can then be freed). */
  stop() {
    this.stopped = true;
    cancelAnimationFrame(this.request);
  }

  setSpeed(speed) {
    this.speed = speed;
  }

  setPlaying(playing) {
    this.playing = playing;
    this.acc = 0;
    this.hooks.onState(playing);
  }

  toggle() {
    this.setPlaying(!this.playing);
  }

  /** Hold the loop (no model work, no drawing, and no frames asked for, whose making costs the
   * page too) while something else needs the cores, e.g. a figure's sweep in the workers;
   * released, it goes on from where it was, with no catch-up. */
  hold(on) {
    this.held = on;
    this.acc = 0;
    if (!on) this.schedule();
  }

  /** One frame of simulated time (1/60 s), or with `stride` one stride; only while paused. */
  step(stride = false) {
    if (this.playing) return;
    this.hooks.step(stride);
    this.hooks.render();
  }

  frame(now) {
    this.scheduled = false;
    if (this.stopped) return;
    if (this.held) {
      this.last = null; // hold(false) asks for frames again
      return;
    }
    const real = this.last === null ? 0 : Math.min((now - this.last) / 1000, MAX_FRAME);
    this.last = now;
    const t0 = performance.now();
    if (this.playing) {
      this.acc += real * this.speed;
      const ticks = Math.floor(this.acc / TICK + 1e-9);
      if (ticks > 0) {
        this.acc -= ticks * TICK;
        this.hooks.advance(ticks * TICK);
      }
    }
    const t1 = performance.now();
    this.hooks.render();
    const t2 = performance.now();
    record(this.modelMs, t1 - t0);
    record(this.drawMs, t2 - t1);
    this.schedule();
  }

  /** Mean milliseconds per frame spent in the model and in drawing, over the last frames (a
   * mean, because the browser rounds each reading to as much as 0.1 ms). */
  timings() {
    return { model: mean(this.modelMs), draw: mean(this.drawMs) };
  }
}

function record(list, x) {
  list.push(x);
  if (list.length > SAMPLES) list.shift();
}

function mean(list) {
  return list.length ? list.reduce((a, b) => a + b, 0) / list.length : null;
}
