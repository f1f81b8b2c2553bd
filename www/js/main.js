// The page: screens (Walk and turn, Steer, Figures, Tour) around one play area, the header's
// projector mode, Copy link, Reset all and help, the link's settings, and the embed mode.
// Each concern lives in its own module; this one only wires them together.
// Data flows controls -> model -> state -> drawing (see js/play/play-area.js).

import init, {
  Simulation, controlTable, parameterTable, presets as presetList, frameLayout, checkControl,
  courses, policies, configurations, exampleSchedules, pushLimit,
} from '../pkg/quadturn.js';
import { PlayArea } from './play/play-area.js';
import { readUrl, linkFor, CONTROL_NAMES } from './controls/url.js';
import { bindShortcuts } from './controls/shortcuts.js';
import { startControls } from './controls/defaults.js';
import { SteerPanel } from './steering/steer.js';
import { Pusher, PUSH_PER_CM, BUTTON_PUSH } from './steering/push.js';
import { Ghost } from './steering/ghost.js';
import { SequencePanel } from './steering/sequence.js';
import { Tour } from './tour/tour.js';
import { bindTabs } from './tabs.js';
import { errorWords } from './controls/labels.js';
import { pageI18n } from './i18n/i18n.js';
import { bindLanguageMenu } from './i18n/menu.js';
import { LOCALES } from './i18n/locales.js';

const $ = (id) => document.getElementById(id);
const SCREENS = ['walk', 'steer', 'figures', 'tour'];

async function main() {
  const [wasm, i18n] = await Promise.all([init(), pageI18n()]);
  const t = (key, args) => i18n.t(key, args);
  const rows = controlTable();
  const layout = frameLayout();
  const presets = presetList();
  const defaults = startControls(rows);

  // The link's settings, each checked by the model's own validation; read once.
  const url = readUrl(location.search, (name, value) => checkControl(name, value));
  const embed = url.embed;
  document.documentElement.classList.toggle('embed', embed);
  const start = { ...defaults, ...url.controls };

  let steer;
  let sequence;
  let ghost;
  let pusher;
  let tour;
  const play = new PlayArea($('play-area'), {
    Simulation,
    memory: wasm.memory,
    layout,
    rows,
    bodyRows: parameterTable().filter((r) => r.group === 'body'),
    start,
    shown: embed ? url.shown ?? CONTROL_NAMES : CONTROL_NAMES,
    presets,
    compact: embed,
    i18n,
    hooks: {
      scene: () => ({ ghost: ghost.scene(), course: steer.coursePath }),
      advance: (s) => ghost.advance(s),
      readout(r) {
        steer.update();
        sequence.update();
        ghost.update();
        pusher.update(r);
        tour.update();
      },
      state: (r) => steer.state(r) ?? sequence.stateText(r),
      reset() {
        steer.beforeReset();
        sequence.stop();
      },
      stop() {
        steer.stop();
        sequence.stop();
      },
      changed: (c) => steer.setCruiseDefault(c.propulsion),
      tap: (p) => steer.placePoint(p.x, p.y),
      pushDrag(g, perCm) {
        const j = pusher.fromDrag(g, perCm);
        return t('push.drag', { size: i18n.qty(j.size, 0, 'g·cm/s'), capped: j.capped ? 'yes' : 'no' });
      },
      pushDrop: (g, perCm) => pusher.apply(pusher.fromDrag(g, perCm)),
      toolChanged(tool) {
        $('goal-tool').setAttribute('aria-pressed', String(tool === 'goal'));
        $('push-tool').setAttribute('aria-pressed', String(tool === 'push'));
      },
    },
  });
  const sim = () => play.sim;
  const handBack = (on) => { if (!on) play.handBack(); };

  steer = new SteerPanel($('box-goal'), {
    courses: courses(),
    policies: policies(),
    configurations: configurations(),
    getSim: sim,
    pose: () => play.pose(),
    propulsion: () => play.values().propulsion,
    contrast: () => document.documentElement.classList.contains('contrast'),
    onStart: () => sequence.dropped(),
    onActive: handBack,
    notice: (text) => play.notice(text),
    i18n,
  });
  sequence = new SequencePanel($('box-seq'), {
    examples: exampleSchedules(),
    getSim: sim,
    restart: () => play.restart(),
    load: (c) => play.setManual(c),
    onStart: () => steer.beforeReset(),
    onActive: handBack,
    i18n,
  });
  ghost = new Ghost($('box-ghost'), {
    Simulation,
    memory: wasm.memory,
    layout,
    rows,
    policies: policies(),
    getSim: sim,
    steer,
    onChange: () => play.renderer.resetView(),
    i18n,
  });
  pusher = new Pusher({
    limit: pushLimit(),
    mass: play.sim.params().body.mass,
    getSim: sim,
    pose: () => play.pose(),
    status: $('push-status'),
    i18n,
  });
  i18n.render($('push-about'), 'push.about', { perCm: i18n.qty(PUSH_PER_CM, 0, 'g·cm/s'), limit: i18n.qty(pushLimit(), 0, 'g·cm/s'), button: i18n.qty(BUTTON_PUSH, 0, 'g·cm/s') });
  $('push-left').addEventListener('click', () => pusher.apply(pusher.sideways(1)));
  $('push-right').addEventListener('click', () => pusher.apply(pusher.sideways(-1)));

  // The tools on the view: chosen on purpose, one at a time; pressed again, off.
  const toggleTool = (tool) => play.setTool(play.tool === tool ? 'none' : tool);
  $('goal-tool').addEventListener('click', () => toggleTool('goal'));
  $('push-tool').addEventListener('click', () => toggleTool('push'));

  // Screens: the tab bar, and the link's hash (#walk, #steer, #figures, #tour) on arrival.
  const steerTabs = bindTabs($('steer-tabs'));
  const screens = bindTabs($('screens'), showScreen, { hide: false });
  function showScreen(id) {
    document.body.dataset.screen = id;
    for (const s of ['steer', 'figures', 'tour']) $(`screen-${s}`).hidden = s !== id;
    $('play-area').hidden = id === 'figures';
    $('play-area').setAttribute('aria-labelledby', `tab-${id === 'figures' ? 'walk' : id}`);
    play.root.querySelector('.pa-controls').hidden = id !== 'walk';
    if (id !== 'steer') play.setTool('none');
    play.closeMenus();
  }
  const fromHash = () => {
    const h = decodeURIComponent(location.hash.slice(1));
    if (!h) return null;
    if (SCREENS.includes(h)) return h;
    play.notice(t('link.screen', { screen: `#${h}`, screens: SCREENS.map((s) => `#${s}`).join(', ') }));
    return null;
  };
  showScreen('walk');
  if (!embed) screens.select(fromHash() ?? 'walk');
  window.addEventListener('hashchange', () => {
    const h = fromHash();
    if (h && !embed) screens.select(h);
  });
  document.addEventListener('quadturn-screen', (e) => screens.select(e.detail, true));

  // Another view (the figures) loads a cell's controls into the live model:
  // document.dispatchEvent(new CustomEvent('quadturn-load', { detail: signedControls })).
  // While the figure screen's workers compute a panel, the live model holds: it would take a
  // core from them, and nobody watches it then.
  document.addEventListener('quadturn-sweep', (e) => play.loop.hold(e.detail.running));
  document.addEventListener('quadturn-load', (e) => {
    play.load({ ...defaults, ...e.detail }, { settled: true });
    if (!play.loop.playing) play.loop.setPlaying(true);
    // What the model took: the sliders' values, on their steps.
    document.dispatchEvent(new CustomEvent('quadturn-loaded', { detail: play.values() }));
  });

  // The Tour: each regime from its settled gait (and its rival beside it as a ghost), at 1x.
  tour = new Tour($('screen-tour'), {
    presets,
    i18n,
    show(controls, rival) {
      ghost.clear();
      play.load(controls, { settled: true });
      if (rival) ghost.startSettled(rival.controls, rival.label);
      play.setSpeed(1);
      if (!play.loop.playing) play.loop.setPlaying(true);
    },
    setUp(controls) {
      ghost.clear();
      play.load(controls);
      play.setSpeed(1);
      play.loop.setPlaying(false);
    },
    measure(controls) {
      const sim = new Simulation({ ...play.sim.params(), controls: { ...play.sim.params().controls, ...controls } });
      try {
        sim.settle();
        return sim.readout();
      } finally {
        sim.free();
      }
    },
    readouts: () => ({ model: play.sim.readout(), ghost: ghost.readout() }),
  });

  // Projector mode: the root's class, which sets the sizes (style.css) and the palettes.
  const projector = (on) => {
    $('contrast').checked = on;
    document.documentElement.classList.toggle('contrast', on);
    play.setContrast(on);
    steer.legend();
  };
  $('contrast').addEventListener('change', () => projector($('contrast').checked));

  // The link is written only here: the settings now, and the screen.
  let toastTimer = null;
  const toast = (text) => {
    $('link-message').textContent = text;
    clearTimeout(toastTimer);
    toastTimer = setTimeout(() => { $('link-message').textContent = ''; }, 8000);
  };
  $('copy-link').addEventListener('click', async () => {
    const href = linkFor({
      controls: play.values(), defaults, speed: play.loop.speed, paused: !play.loop.playing,
      projector: $('contrast').checked, screen: screens.current(), locale: i18n.given ? i18n.locale : null,
    });
    history.replaceState(null, '', href);
    try {
      await navigator.clipboard.writeText(href);
      toast(t('link.copied'));
    } catch {
      toast(t('link.shown', { href }));
    }
  });

  // Reset all: every control of every screen back to its default, and a clean address (so a
  // reload starts fresh too). Projector mode is how the room sees the page, not a setting of
  // the model: it stays. The sliders first: the goal form's cruise follows the leg force.
  $('reset-all').addEventListener('click', () => {
    ghost.clear();
    sequence.resetForm();
    play.resetAll(defaults);
    steer.resetForm();
    document.dispatchEvent(new CustomEvent('quadturn-reset-all')); // the Figures screen's form
    tour.reset();
    steerTabs.select('goal');
    screens.select('walk');
    $('help').close();
    history.replaceState(null, '', location.pathname);
    toast(t('resetAll.done'));
  });

  $('help-open').addEventListener('click', () => $('help').showModal());
  $('help-close').addEventListener('click', () => $('help').close());

  bindShortcuts({ toggle: () => play.loop.toggle(), step: (stride) => play.loop.step(stride), reset: () => play.reset() });

  // The rest of the link: speed, paused, projector; and what in it was wrong.
  if (url.speed) play.setSpeed(url.speed);
  if (url.paused) play.loop.setPlaying(false);
  if (url.projector) projector(true);
  const linkErrors = url.errors.map((e) => (e.key ? t(e.key, e.args) : errorWords(i18n, e.message)));
  if (i18n.linkError !== null) linkErrors.push(t('link.locale', { value: i18n.linkError, locales: LOCALES.map((l) => l.code).join(', ') }));
  if (linkErrors.length) play.notice(t('link.errors', { errors: linkErrors.join('; ') }));

  // The language menu: the same settings in another language.
  bindLanguageMenu($('locale'), $('locale-menu'), i18n, (code) => linkFor({
    controls: play.values(), defaults, speed: play.loop.speed, paused: !play.loop.playing,
    projector: $('contrast').checked, screen: screens.current(), locale: code,
  }));

  $('noscript-message').hidden = true;
  document.body.dataset.ready = '1';
}

main().catch(async (e) => {
  const el = $('noscript-message');
  const i18n = await pageI18n().catch(() => null);
  const why = String(e.message ?? e);
  el.textContent = i18n ? i18n.t('app.failed', { why }) : `The model could not start: ${why}`;
  el.hidden = false;
  console.error(e);
});
