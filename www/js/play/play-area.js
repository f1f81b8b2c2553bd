// The play area: one live model with its view, the measures beside it, the time controls under
// it, the footfall strip and the sliders. It is built into the element it is given and looks
// nothing up outside it, so a page, an embed or a custom element can each host one; what drives
// the model from outside (a goal, a schedule, a ghost, pushes) comes in through `hooks`.
//
// Data flows one way: controls -> model (Simulation) -> state (frame views, readout) -> drawing.
// What the measures say of the gait is the model's verdict (readout().state): the figures'
// steady-turn rule, applied in the model, never here.

import { PLAY_AREA_HTML } from './markup.js';
import { StateViews } from '../../pkg/views.js';
import { Loop } from './loop.js';
import { Renderer } from './draw.js';
import { Footfalls } from './footfall.js';
import { Measures, stateText, verdictSpeech } from './measures.js';
import { bindTools } from './tools.js';
import { drawKey } from './key.js';
import { ControlPanel } from '../controls/sliders.js';
import { TURNING, fallWords } from '../controls/labels.js';
import { localize } from '../i18n/i18n.js';

const READOUT_MS = 100;
/** What one press of Step advances: a frame at 60 frames per second (s). */
export const STEP_SECONDS = 1 / 60;
/** Fewest milliseconds between two things the status line tells a screen reader. */
const ANNOUNCE_MS = 4000;
/** Simulated seconds of the page's own start a smaller turn must stand, off-screen, before
 * "Turn less and reset" takes it. */
const PROBE_SECONDS = 40;
/** The fractions of the turn "Turn less and reset" tries, in order. */
const BACKOFF = [0.5, 0.25, 0.125, 0.0625];
const TOOLS = ['goal', 'push'];
const LOCKS = ['goal', 'schedule'];

const noop = () => {};

/** The measures under the view, by name (their outputs are #out-NAME). */
export const MEASURES = ['speed', 'curvature', 'radius'];

/** A preset's name (preset.ID.name), the model's own if the tables lack it. */
export function presetName(i18n, p) {
  return i18n.has(`preset.${p.id}.name`) ? i18n.t(`preset.${p.id}.name`) : p.name;
}

/** A preset's description in words (preset.ID.description), with its controls and its regime's
 * speed band (the paper's) as the model has them. */
export function presetDescription(i18n, p) {
  if (!i18n.has(`preset.${p.id}.description`)) return p.description;
  const c = p.controls;
  const band = p.regime?.turn ?? {};
  return i18n.t(`preset.${p.id}.description`, {
    propulsion: i18n.qty(c.propulsion, 0, 'dyn'),
    bending: i18n.qty(c.bending, 2, 'rad', { trim: true }),
    lateralForce: i18n.qty(c['lateral-force'], 0, 'dyn'),
    lateralShift: i18n.qty(c['lateral-shift'], 2, 'cm', { trim: true }),
    axialShift: i18n.qty(c['axial-shift'], 2, 'cm', { trim: true }),
    low: i18n.num(band.low ?? NaN, 1, { trim: true }),
    high: i18n.num(band.high ?? NaN, 1, { trim: true }),
  });
}

export class PlayArea {
  /**
   * @param {HTMLElement} root an empty element to build the play area in
   * @param {object} o Simulation (the wasm class), memory (the wasm memory), layout
   *   (frameLayout()), rows (controlTable()), bodyRows (the body's rows of parameterTable(), to
   *   define the symbols in the sliders' details), start (controls to start from), shown (names of
   *   the sliders to show), presets (presets() or null for none), footfall (bool), compact
   *   (bool: the play area alone in a small frame, as the page's embed and the <quadturn-sim>
   *   element show it: no presets, no footfall strip, the sliders beside the view), i18n (the
   *   words, js/i18n), hooks:
   *   { scene() -> {ghost, course}, advance(s) (also after a Step, with the seconds it took),
   *     readout(r), state(r) -> text|null,
   *     reset() to stop what drives the model before a reset, stop() for the Stop button by
   *     locked sliders, changed(controls) after a change by hand, tap({x, y}) with the goal tool,
   *     pushDrag(g, cssPerCm) -> label, pushDrop(g, cssPerCm), toolChanged(tool) }
   */
  constructor(root, o) {
    this.root = root;
    this.hooks = { scene: () => ({}), advance: noop, readout: noop, state: () => null, reset: noop, stop: noop, changed: noop, tap: noop, pushDrag: () => '', pushDrop: noop, toolChanged: noop, ...o.hooks };
    this.layout = o.layout;
    this.i18n = o.i18n;
    root.classList.add('play-area');
    root.classList.toggle('compact', Boolean(o.compact));
    root.innerHTML = PLAY_AREA_HTML;
    localize(root, o.i18n);
    this.$ = (id) => root.querySelector(`#${id}`);
    for (const option of this.$('speed').options) option.textContent = o.i18n.t('time.speedOption', { speed: o.i18n.num(Number(option.value), 2, { trim: true }) });

    this.Simulation = o.Simulation;
    this.compact = Boolean(o.compact);
    this.sim = new o.Simulation(o.start);
    this.views = new StateViews(o.memory, o.layout);
    this.renderer = new Renderer(this.$('view'), o.layout, o.i18n);
    this.footfalls = new Footfalls(this.$('footfall'), o.i18n);
    this.measures = new Measures(root, o.i18n);
    this.tool = 'none';
    this.drag = null; // the push being dragged, for drawing its arrow
    this.fallen = false;
    this.locked = null; // null (manual) or the mode that drives the sliders
    this.spoken = { key: null, at: -Infinity }; // the status line's last words, and when

    this.panel = new ControlPanel(root.querySelector('.pa-controls'), o.rows, {
      shown: o.shown,
      bodyRows: o.bodyRows ?? [],
      i18n: o.i18n,
      onChange: (c) => this.changedByHand(c),
    });
    this.panel.set(o.start);
    this.renderer.set({ propulsion: o.start.propulsion });
    root.querySelector('.pa-footfall').hidden = o.footfall === false || Boolean(o.compact);
    this.presets(o.compact ? null : o.presets);

    this.loop = new Loop({
      advance: (s) => {
        this.sim.advance(s);
        this.hooks.advance(s);
      },
      step: (stride) => {
        if (this.sim.failed()) return;
        let seconds = STEP_SECONDS;
        if (stride) seconds = this.sim.advanceStride();
        else this.sim.advance(seconds);
        this.hooks.advance(seconds);
        this.update();
      },
      render: () => this.render(),
      onState: (playing) => {
        this.$('play').setAttribute('aria-pressed', String(playing));
        this.$('play').textContent = this.i18n.t(playing ? 'time.pause' : 'time.play');
      },
    });
    this.timeControls();
    this.viewOptions();
    this.fallActions();
    this.tools();
    this.$('manual-stop').addEventListener('click', () => this.hooks.stop());
    drawKey(this.$('key'), false, o.i18n);
    this.readTimer = setInterval(() => this.update(), READOUT_MS);
    this.perfTimer = setInterval(() => this.measures.timings(this.loop.timings()), 1000);
  }

  /** The body's pose now, from the frame: {t, x, y, yaw}. */
  pose() {
    const f = this.views.frame(this.sim);
    const L = this.layout;
    return { t: f[L.t], x: f[L.x], y: f[L.y], yaw: f[L.yaw] };
  }

  values() {
    return this.panel.values();
  }

  // ---------------------------------------------------------------- controls

  changedByHand(c) {
    this.apply(c);
    this.clearPreset();
    this.hooks.changed(c);
  }

  /** The controls as the model's targets (it slews to them). */
  apply(c) {
    this.renderer.set({ propulsion: c.propulsion });
    for (const [name, value] of Object.entries(c)) this.sim.setControl(name, value);
  }

  /** Controls chosen from outside the sliders (a preset, a figure's cell, a tour step): shown on
   * the sliders and given to the model. */
  setManual(c) {
    this.panel.set(c);
    this.apply(this.panel.values());
  }

  /** Controls given exactly (an element's attributes, already checked one by one): the model
   * takes them as they are, together (an error leaves every target as it was), and the sliders
   * show them as near as their steps allow. */
  setExact(c) {
    this.sim.setControls(c);
    this.panel.set(c);
    if (c.propulsion !== undefined) this.renderer.set({ propulsion: c.propulsion });
  }

  /** Show these sliders only (names of controls). */
  setShown(names) {
    this.panel.setShown(names);
  }

  /** Show these of the measures under the view only: any of speed, curvature, radius. */
  showMeasures(names) {
    for (const name of MEASURES) this.$(`out-${name}`).closest('.m').hidden = !names.includes(name);
  }

  /** Manual control from a reset with these controls; `settled`: with the start-up run
   * off-screen (Simulation.settle), so the gait is the settled one at once. */
  load(c, { settled = false } = {}) {
    this.hooks.reset();
    this.setManual(c);
    this.restart({ settled });
    this.clearPreset();
  }

  presets(list) {
    const box = this.root.querySelector('.presets');
    box.hidden = !list;
    if (!list) return;
    const select = this.$('preset');
    for (const p of list) select.append(new Option(presetName(this.i18n, p), p.id));
    select.addEventListener('change', () => {
      const p = list.find((x) => x.id === select.value);
      if (!p) return;
      this.load(p.controls, { settled: true });
      select.value = p.id;
      this.$('preset-description').textContent = this.i18n.t('preset.started', { description: presetDescription(this.i18n, p) });
    });
  }

  clearPreset() {
    this.$('preset').value = '';
    this.$('preset-description').textContent = '';
  }

  /** While a goal or a schedule drives the model, the sliders show what it applies and take no
   * input (a slider moved by hand would fight the controller); a Stop sits next to them. */
  lock(mode) {
    if (mode === this.locked) return;
    this.locked = mode;
    this.$('manual-controls').disabled = Boolean(mode);
    this.$('manual-note').hidden = !mode;
    this.$('manual-note-text').textContent = LOCKS.includes(mode) ? this.i18n.t(`lock.${mode}`) : '';
  }

  /** Manual control again: the sliders take the model's targets (the controls last in use). */
  handBack() {
    this.lock(null);
    const c = this.sim.readout().target;
    this.panel.set(c);
    this.renderer.set({ propulsion: c.propulsion });
    this.hooks.changed(this.panel.values());
  }

  // ---------------------------------------------------------------- time

  timeControls() {
    this.$('play').addEventListener('click', () => this.loop.toggle());
    this.$('step').addEventListener('click', (e) => this.loop.step(e.shiftKey));
    this.$('reset').addEventListener('click', () => this.reset());
    this.$('speed').addEventListener('change', (e) => this.loop.setSpeed(Number(e.target.value)));
  }

  setSpeed(speed) {
    this.loop.setSpeed(speed);
    this.$('speed').value = String(speed);
  }

  /** Reset the model and what the play area keeps about its run; `settled`: run its start-up
   * off-screen first. */
  restart({ settled = false } = {}) {
    if (settled) this.sim.settle();
    else this.sim.reset();
    this.footfalls.clear();
    this.renderer.resetView();
    this.fallen = false;
    this.$('failure').hidden = true;
    this.$('backoff-text').hidden = true;
    this.spoken = { key: null, at: -Infinity };
    this.keepClear();
    this.update();
    this.render();
  }

  /** The Reset button: back to manual control, and the model from the start. */
  reset() {
    this.hooks.reset();
    this.restart();
  }

  // ---------------------------------------------------------------- the view

  render() {
    this.footfalls.update(this.sim);
    const canvas = this.renderer.canvas;
    if (!canvas.clientWidth) return; // not on screen: nothing to draw
    const f = this.views.frame(this.sim);
    const extra = this.hooks.scene();
    this.renderer.draw({ main: { frame: f, trace: this.views.trace(this.sim) }, ghost: extra.ghost ?? null, course: extra.course ?? null, drag: this.drag });
    if (!this.$('footfall').closest('[hidden]')) this.footfalls.draw(f[this.layout.t], this.renderer.options.contrast);
  }

  viewOptions() {
    const options = () => this.renderer.set({
      follow: this.$('follow').checked,
      forces: this.$('show-forces').checked,
      loads: this.$('show-loads').checked,
    });
    for (const id of ['follow', 'show-forces', 'show-loads']) this.$(id).addEventListener('change', options);
    this.menu('view-toggle', 'view-panel');
    this.menu('more-toggle', 'more');
    this.$('notice-close').addEventListener('click', () => this.notice(''));
  }

  /** A button that shows and hides a panel over the view (nothing else moves). */
  menu(buttonId, panelId) {
    const button = this.$(buttonId);
    const panel = this.$(panelId);
    const set = (open) => {
      panel.hidden = !open;
      button.setAttribute('aria-expanded', String(open));
    };
    button.addEventListener('click', () => set(panel.hidden));
    panel.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        set(false);
        button.focus();
      }
    });
    this.closers = [...(this.closers ?? []), () => set(false)];
  }

  closeMenus() {
    for (const close of this.closers ?? []) close();
  }

  setContrast(on) {
    this.renderer.set({ contrast: on });
    drawKey(this.$('key'), on, this.i18n);
  }

  /** A message on the view (a bad link, a goal that could not start), until closed; ''
   * removes it. */
  notice(text) {
    this.$('url-message').textContent = text;
    this.$('notice').hidden = !text;
    this.keepClear();
  }

  /** The messages on the view (a notice, a fall) sit at its foot; the drawing keeps the
   * animal in the part above them, so that nothing covers it. */
  keepClear() {
    const box = this.$('messages');
    const shown = [...box.children].some((c) => !c.hidden);
    const stage = this.$('view').getBoundingClientRect();
    const inset = shown ? Math.max(0, stage.bottom - box.getBoundingClientRect().top) : 0;
    this.renderer.set({ inset: { top: 0, bottom: inset } });
  }

  // ---------------------------------------------------------------- tools on the view

  tools() {
    const canvas = this.$('view');
    bindTools(canvas, {
      tool: () => this.tool,
      tap: (x, y) => {
        const p = this.renderer.toWorld(x, y);
        if (p) this.hooks.tap(p);
      },
      drag: (g) => {
        this.drag = { ...g, label: this.hooks.pushDrag(g, this.renderer.cssPerCm()) };
      },
      drop: (g) => {
        this.drag = null;
        this.hooks.pushDrop(g, this.renderer.cssPerCm());
      },
      cancel: () => {
        this.drag = null;
      },
    });
    this.$('tool-done').addEventListener('click', () => this.setTool('none'));
  }

  /** 'none' (the view takes no gesture: a swipe scrolls), 'goal' or 'push'. */
  setTool(tool) {
    if (tool === this.tool) return;
    this.tool = tool;
    this.drag = null;
    this.$('view').dataset.tool = tool;
    this.$('tool-chip').hidden = tool === 'none';
    this.$('tool-text').textContent = TOOLS.includes(tool) ? this.i18n.t(`tool.${tool}`) : '';
    this.hooks.toolChanged(tool);
  }

  // ---------------------------------------------------------------- falls

  fallActions() {
    this.$('recover-reset').addEventListener('click', () => this.reset());
    // Backing off a turn is a manual act: a goal or a schedule stops.
    this.$('recover-backoff').addEventListener('click', () => {
      this.hooks.reset();
      const c = this.panel.values();
      const { controls, fraction } = this.turnLess(c);
      this.setManual(controls);
      this.restart();
      const i18n = this.i18n;
      this.$('backoff-text').textContent = fraction
        ? i18n.t('fall.backedOff', { part: 1 / fraction, seconds: i18n.qty(PROBE_SECONDS, 0, 's') })
        : i18n.t('fall.turnedOff', { part: 1 / BACKOFF[BACKOFF.length - 1] });
      this.$('backoff-text').hidden = false;
    });
  }

  /** The largest of the BACKOFF fractions of the turn (on the sliders' steps) that stands
   * through PROBE_SECONDS of the page's start in a trial run off-screen, or no turn at all. */
  turnLess(c) {
    for (const fraction of BACKOFF) {
      const smaller = { ...c };
      for (const name of TURNING) smaller[name] = this.panel.snap(name, c[name] * fraction);
      if (TURNING.every((n) => smaller[n] === 0)) break;
      if (this.stands(smaller)) return { controls: smaller, fraction };
    }
    return { controls: { ...c, ...Object.fromEntries(TURNING.map((n) => [n, 0])) }, fraction: 0 };
  }

  /** Whether a run of these controls from the page's start stands for PROBE_SECONDS. */
  stands(controls) {
    const params = this.sim.params();
    const probe = new this.Simulation({ ...params, controls: { ...params.controls, ...controls } });
    try {
      for (let t = 0; t < PROBE_SECONDS && !probe.failed(); t++) probe.advance(1);
      return !probe.failed();
    } finally {
      probe.free();
    }
  }

  // ---------------------------------------------------------------- the readout, a few times a second

  update() {
    const r = this.sim.readout();
    const driven = r.mode === 'manual' ? null : r.mode;
    if (driven) {
      this.lock(driven);
      this.panel.set(r.applied);
    } else if (this.locked) {
      this.handBack();
    }
    this.measures.show(r, this.pose(), this.hooks.state(r) ?? stateText(this.i18n, r));
    if (this.fallen || !this.$('notice').hidden) this.keepClear(); // the window may have changed
    this.announce(r);
    this.hooks.readout(r);
    if (r.failure && !this.fallen) {
      this.fallen = true;
      // Told once, here, beside the animal; in a small frame only the reason's first words.
      const why = fallWords(this.i18n, r.failure, { short: this.compact });
      this.$('failure-text').textContent = this.i18n.t('fall.at', { time: this.i18n.qty(r.failure.time, 2, 's'), why });
      this.$('failure').hidden = false;
      this.keepClear();
    }
  }

  /** The status line: the verdict when it changes, at most every ANNOUNCE_MS (a fall is told by
   * the fall's own alert, a goal or a sequence by its panel). */
  announce(r) {
    const speech = r.mode === 'manual' ? verdictSpeech(this.i18n, r) : null;
    const key = speech && `${r.state}/${r.unsteady}`;
    const now = performance.now();
    if (!speech || key === this.spoken.key || now - this.spoken.at < ANNOUNCE_MS) return;
    this.spoken = { key, at: now };
    this.$('announce-state').textContent = speech;
  }

  // ---------------------------------------------------------------- everything back

  /** Every default again: controls, turn direction, speed, playing, view options, tool, panels. */
  resetAll(defaults) {
    this.hooks.reset();
    this.setTool('none');
    this.panel.reset(defaults);
    this.apply(this.panel.values());
    this.setSpeed(1);
    this.loop.setPlaying(true);
    this.$('follow').checked = true;
    this.$('show-forces').checked = false;
    this.$('show-loads').checked = false;
    this.renderer.set({ follow: true, forces: false, loads: false });
    this.closeMenus();
    this.clearPreset();
    this.notice('');
    this.restart();
  }

  // ---------------------------------------------------------------- the end

  /** Stop the loop and the readouts, free the model and empty the root: the play area is gone
   * (an element removed from its page). */
  destroy() {
    this.loop.stop();
    clearInterval(this.readTimer);
    clearInterval(this.perfTimer);
    this.sim.free();
    this.sim = null;
    this.root.replaceChildren();
  }
}
