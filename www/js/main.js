// Wiring: controls -> model -> state -> drawing. Each concern lives in its own module.

import init, {
  Simulation, controlTable, presets as presetList, frameLayout, checkControl,
  courses, policies, configurations, exampleSchedules, pushLimit,
} from '../pkg/quadturn.js';
import { StateViews, namedControls as named } from './play/state.js';
import { Loop } from './play/loop.js';
import { Renderer } from './play/draw.js';
import { Footfalls } from './play/footfall.js';
import { ControlPanel, bindShortcuts } from './controls/controls.js';
import { showReadout, showTimings } from './play/readouts.js';
import { readUrl, writeUrl } from './controls/url.js';
import { SteerPanel } from './steering/steer.js';
import { Pusher, PUSH_PER_CM, BUTTON_PUSH } from './steering/push.js';
import { bindGestures } from './play/gestures.js';
import { Ghost } from './steering/ghost.js';
import { SequencePanel } from './steering/sequence.js';

const $ = (id) => document.getElementById(id);
const TURNING = ['bending', 'lateral-force', 'lateral-shift'];

function message(id, text) {
  const el = $(id);
  el.textContent = text;
  el.hidden = !text;
}

async function main() {
  const wasm = await init();
  const rows = controlTable();
  const layout = frameLayout();
  const presets = presetList();
  const defaults = Object.fromEntries(rows.map((r) => [r.name, r.default]));
  const axialDefault = 1; // the page starts in the regime where slow walking is stable
  defaults['axial-shift'] = axialDefault;

  // The URL's parameters, each checked by the model's own validation.
  const url = readUrl(location.search, (name, value) => checkControl(name, value));
  message('url-message', url.errors.length
    ? `Ignored in the link (defaults used instead): ${url.errors.join('; ')}.`
    : '');
  const start = { ...defaults, ...url.controls };

  const sim = new Simulation(start);
  const views = new StateViews(wasm.memory, layout);
  const renderer = new Renderer($('view'), layout);
  const footfalls = new Footfalls($('footfall'));
  let fallenShown = false;
  let drag = null; // the push being dragged on the canvas, for drawing its arrow

  const pose = () => {
    const f = views.frame(sim);
    return { t: f[layout.t], x: f[layout.x], y: f[layout.y], yaw: f[layout.yaw] };
  };

  const panel = new ControlPanel(rows, {
    onChange(controls) {
      renderer.set({ propulsion: controls.propulsion });
      for (const [name, value] of Object.entries(controls)) sim.setControl(name, value);
      writeUrl(controls, defaults, loop.speed);
      steer.setCruiseDefault(controls.propulsion);
      $('preset').value = '';
      $('preset-description').textContent = '';
    },
  });
  panel.set(start);
  renderer.set({ propulsion: start.propulsion });

  // While a goal or a schedule drives the model, the sliders show what it applies and take no
  // input: a slider moved by hand would fight the controller, and the person would not see
  // which of the two was steering. One disabled fieldset holds them all, so the controls keep
  // their own disabled states for when it is enabled again.
  let locked = false;
  function lock(on) {
    if (on === locked) return;
    locked = on;
    $('manual-controls').disabled = on;
    $('manual-note').hidden = !on;
  }

  /** Manual control again: the sliders take the model's targets (the controller's last controls). */
  function handBack() {
    lock(false);
    const c = named(sim.readout().target);
    panel.set(c);
    renderer.set({ propulsion: c.propulsion });
    writeUrl(panel.values(), defaults, loop.speed);
  }

  const steer = new SteerPanel({
    courses: courses(),
    policies: policies(),
    configurations: configurations(),
    getSim: () => sim,
    pose,
    propulsion: () => panel.values().propulsion,
    contrast: () => renderer.options.contrast,
    onStart: () => sequence.dropped(),
    onActive: (on) => (on ? lock(true) : handBack()),
  });
  const sequence = new SequencePanel({
    examples: exampleSchedules(),
    getSim: () => sim,
    restart: resetModel,
    load: setManual,
    onStart: () => steer.stop(),
    onActive: (on) => (on ? lock(true) : handBack()),
  });
  const ghost = new Ghost({
    memory: wasm.memory,
    layout,
    rows,
    policies: policies(),
    getSim: () => sim,
    steer,
    onChange: () => renderer.resetView(),
  });
  const pusher = new Pusher({
    limit: pushLimit(),
    mass: sim.params().body.mass,
    getSim: () => sim,
    pose,
    status: $('push-status'),
  });
  $('push-scale').textContent = String(PUSH_PER_CM);
  $('push-limit').textContent = String(pushLimit());
  $('push-button').textContent = String(BUTTON_PUSH);

  /** Reset the model and what the page keeps about its run. */
  function resetModel() {
    sim.reset();
    footfalls.clear();
    renderer.resetView();
    fallenShown = false;
    $('failure').hidden = true;
  }

  /** Reset, then start again whatever was driving the model (goal or schedule) from its start. */
  function restart() {
    sequence.beforeReset();
    resetModel();
    steer.afterReset();
    sequence.afterReset();
    render();
  }

  function render() {
    footfalls.update(sim);
    const f = views.frame(sim);
    renderer.draw({ main: { frame: f, trace: views.trace(sim) }, ghost: ghost.scene(), course: steer.coursePath, drag });
    footfalls.draw(f[layout.t], renderer.options.contrast);
  }

  const loop = new Loop({
    advance: (s) => {
      sim.advance(s);
      ghost.advance(s);
    },
    step: () => {
      sim.step();
      ghost.step();
    },
    render,
    onState(playing) {
      $('play').setAttribute('aria-pressed', String(playing));
      $('play').textContent = playing ? 'Pause' : 'Play';
    },
  });
  if (url.speed) {
    loop.setSpeed(url.speed);
    $('speed').value = String(url.speed);
  }
  if (url.paused) loop.setPlaying(false);

  // Transport.
  $('play').addEventListener('click', () => loop.toggle());
  $('step').addEventListener('click', () => loop.step());
  $('reset').addEventListener('click', restart);
  $('speed').addEventListener('change', (e) => {
    loop.setSpeed(Number(e.target.value));
    writeUrl(panel.values(), defaults, loop.speed);
  });
  bindShortcuts({ toggle: () => loop.toggle(), step: () => loop.step(), reset: restart });

  // The canvas: a tap sends the animal to that point, a drag pushes it.
  bindGestures($('view'), {
    tap(x, y) {
      const p = renderer.toWorld(x, y);
      if (p) steer.placePoint(p.x, p.y);
    },
    drag(g) {
      const j = pusher.fromDrag(g, renderer.cssPerCm());
      drag = { ...g, label: `${j.size.toFixed(0)} g·cm/s${j.capped ? ' (limit)' : ''}` };
    },
    drop(g) {
      drag = null;
      pusher.apply(pusher.fromDrag(g, renderer.cssPerCm()));
    },
    cancel() {
      drag = null;
    },
  });
  $('push-left').addEventListener('click', () => pusher.apply(pusher.sideways(1)));
  $('push-right').addEventListener('click', () => pusher.apply(pusher.sideways(-1)));

  /** Controls chosen from outside the sliders: on the sliders and the model's targets. */
  function setManual(c) {
    $('turn-left').checked = true;
    panel.set(c);
    renderer.set({ propulsion: c.propulsion });
    for (const [name, value] of Object.entries(panel.values())) sim.setControl(name, value);
    writeUrl(panel.values(), defaults, loop.speed);
    steer.setCruiseDefault(c.propulsion);
  }

  /** A preset or a figure's cell: manual control from a reset. */
  function load(c) {
    steer.stop();
    sequence.stop();
    setManual(c);
    restart();
  }

  // Presets: each resets the model into one of the paper's regimes.
  for (const p of presets) $('preset').append(new Option(p.name, p.id));
  $('preset').addEventListener('change', (e) => {
    const p = presets.find((x) => x.id === e.target.value);
    if (!p) return;
    load(named(p.controls));
    $('preset-description').textContent = p.description;
    $('preset').value = p.id;
  });

  // Another view (the figures) can load a cell's controls into the live model:
  // document.dispatchEvent(new CustomEvent('quadturn-load', { detail: signedControls })).
  document.addEventListener('quadturn-load', (e) => {
    load({ ...defaults, ...e.detail });
    $('preset').value = '';
    $('preset-description').textContent = '';
    if (!loop.playing) loop.setPlaying(true);
    $('view').scrollIntoView({ block: 'nearest' });
  });

  // Recovering from a fall. Backing off a turn is a manual act: a goal or schedule stops.
  $('recover-reset').addEventListener('click', restart);
  $('recover-backoff').addEventListener('click', () => {
    steer.stop();
    sequence.stop();
    const c = panel.values();
    for (const name of TURNING) c[name] = c[name] / 2;
    panel.set(c);
    for (const [name, value] of Object.entries(c)) sim.setControl(name, value);
    writeUrl(c, defaults, loop.speed);
    restart();
  });

  // View options.
  const options = () => renderer.set({
    follow: $('follow').checked,
    forces: $('show-forces').checked,
    loads: $('show-loads').checked,
    contrast: $('contrast').checked,
  });
  for (const id of ['follow', 'show-forces', 'show-loads']) $(id).addEventListener('change', options);
  $('contrast').addEventListener('change', () => {
    document.body.classList.toggle('contrast', $('contrast').checked);
    options();
    steer.legend();
  });
  $('copy-link').addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      message('url-message', 'Link copied: it opens the page with these settings.');
    } catch {
      message('url-message', `Link to these settings: ${location.href}`);
    }
  });

  // Low-rate readouts, the controller's and the ghost's status, and the fall message.
  setInterval(() => {
    const r = sim.readout();
    showReadout(r, pose());
    lock(r.mode !== 'manual');
    if (locked) panel.set(named(r.applied));
    steer.update();
    sequence.update();
    ghost.update();
    pusher.update(r);
    if (r.failure && !fallenShown) {
      fallenShown = true;
      $('failure-text').textContent = `The model fell at t = ${r.failure.time.toFixed(2)} s: ${r.failure.text}. `
        + 'Reset to try again, or back off the turn.';
      $('failure').hidden = false;
    }
  }, 100);
  setInterval(() => showTimings(loop.timings()), 1000);

  $('noscript-message').hidden = true;
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  message('noscript-message', `The model could not start: ${e.message ?? e}`);
  console.error(e);
});
