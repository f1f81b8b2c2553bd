// The play area: one live model with its view, the measures beside it, the time controls under
// it, the footfall strip and the sliders. It is built into the element it is given and looks
// nothing up outside it, so a page, an embed or a custom element can each host one; what drives
// the model from outside (a goal, a schedule, a ghost, pushes) comes in through `hooks`.
//
// Data flows one way: controls -> model (Simulation) -> state (frame views, readout) -> drawing.

import { PLAY_AREA_HTML } from './markup.js';
import { StateViews } from '../../pkg/views.js';
import { Loop } from './loop.js';
import { Renderer } from './draw.js';
import { Footfalls } from './footfall.js';
import { Measures, stateText, fallWords } from './measures.js';
import { bindTools } from './tools.js';
import { drawKey } from './key.js';
import { ControlPanel } from '../controls/sliders.js';
import { TURNING } from '../controls/labels.js';

const READOUT_MS = 100;
const TOOL_TEXT = {
  goal: 'Goal tool: tap or click the view to send the animal there.',
  push: 'Push tool: drag on the view to push the body (Esc cancels a drag).',
};
const LOCK_TEXT = {
  goal: 'A goal is steering: the sliders show what it applies.',
  schedule: 'A sequence is running: the sliders show what it applies.',
};

const noop = () => {};

/** The measures under the view, by name (their outputs are #out-NAME). */
export const MEASURES = ['speed', 'curvature', 'radius'];

export class PlayArea {
  /**
   * @param {HTMLElement} root an empty element to build the play area in
   * @param {object} o Simulation (the wasm class), memory (the wasm memory), layout
   *   (frameLayout()), rows (controlTable()), start (controls to start from), shown (names of
   *   the sliders to show), presets (presets() or null for none), footfall (bool), compact
   *   (bool: the play area alone in a small frame, as the page's embed and the <quadturn-sim>
   *   element show it: no presets, no footfall strip, the sliders beside the view), hooks:
   *   { scene() -> {ghost, course}, advance(s), step(), readout(r), state(r) -> text|null,
   *     reset() to stop what drives the model before a reset, stop() for the Stop button by
   *     locked sliders, changed(controls) after a change by hand, tap({x, y}) with the goal tool,
   *     pushDrag(g, cssPerCm) -> label, pushDrop(g, cssPerCm), toolChanged(tool) }
   */
  constructor(root, o) {
    this.root = root;
    this.hooks = { scene: () => ({}), advance: noop, step: noop, readout: noop, state: () => null, reset: noop, stop: noop, changed: noop, tap: noop, pushDrag: () => '', pushDrop: noop, toolChanged: noop, ...o.hooks };
    this.layout = o.layout;
    root.classList.add('play-area');
    root.classList.toggle('compact', Boolean(o.compact));
    root.innerHTML = PLAY_AREA_HTML;
    this.$ = (id) => root.querySelector(`#${id}`);

    this.sim = new o.Simulation(o.start);
    this.views = new StateViews(o.memory, o.layout);
    this.renderer = new Renderer(this.$('view'), o.layout);
    this.footfalls = new Footfalls(this.$('footfall'));
    this.measures = new Measures(root);
    this.tool = 'none';
    this.drag = null; // the push being dragged, for drawing its arrow
    this.fallen = false;
    this.locked = null; // null (manual) or the mode that drives the sliders

    this.panel = new ControlPanel(root.querySelector('.pa-controls'), o.rows, {
      shown: o.shown,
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
      step: () => {
        this.sim.step();
        this.hooks.step();
      },
      render: () => this.render(),
      onState: (playing) => {
        this.$('play').setAttribute('aria-pressed', String(playing));
        this.$('play').textContent = playing ? 'Pause' : 'Play';
      },
    });
    this.timeControls();
    this.viewOptions();
    this.fallActions();
    this.tools();
    this.$('manual-stop').addEventListener('click', () => this.hooks.stop());
    drawKey(this.$('key'), false);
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

  /** Manual control from a reset with these controls. */
  load(c) {
    this.hooks.reset();
    this.setManual(c);
    this.restart();
    this.clearPreset();
  }

  presets(list) {
    const box = this.root.querySelector('.presets');
    box.hidden = !list;
    if (!list) return;
    const select = this.$('preset');
    for (const p of list) select.append(new Option(p.name, p.id));
    select.addEventListener('change', () => {
      const p = list.find((x) => x.id === select.value);
      if (!p) return;
      this.load(p.controls);
      select.value = p.id;
      this.$('preset-description').textContent = p.description;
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
    this.$('manual-note-text').textContent = mode ? LOCK_TEXT[mode] ?? '' : '';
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
    this.$('step').addEventListener('click', () => this.loop.step());
    this.$('reset').addEventListener('click', () => this.reset());
    this.$('speed').addEventListener('change', (e) => this.loop.setSpeed(Number(e.target.value)));
  }

  setSpeed(speed) {
    this.loop.setSpeed(speed);
    this.$('speed').value = String(speed);
  }

  /** Reset the model and what the play area keeps about its run. */
  restart() {
    this.sim.reset();
    this.footfalls.clear();
    this.renderer.resetView();
    this.fallen = false;
    this.$('failure').hidden = true;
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
    drawKey(this.$('key'), on);
  }

  /** A message on the view (a bad link, say), until closed; '' removes it. */
  notice(text) {
    this.$('url-message').textContent = text;
    this.$('notice').hidden = !text;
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
    this.$('tool-text').textContent = TOOL_TEXT[tool] ?? '';
    this.hooks.toolChanged(tool);
  }

  // ---------------------------------------------------------------- falls

  fallActions() {
    this.$('recover-reset').addEventListener('click', () => this.reset());
    // Backing off a turn is a manual act: a goal or a schedule stops.
    this.$('recover-backoff').addEventListener('click', () => {
      this.hooks.reset();
      const c = this.panel.values();
      for (const name of TURNING) c[name] /= 2;
      this.setManual(c);
      this.restart();
    });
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
    this.measures.show(r, this.pose(), this.hooks.state(r) ?? stateText(r));
    this.hooks.readout(r);
    if (r.failure && !this.fallen) {
      this.fallen = true;
      this.$('failure-text').textContent = `Fell at t = ${r.failure.time.toFixed(2)} s: ${fallWords(r.failure)}.`;
      this.$('failure').hidden = false;
    }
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
