// <quadturn-sim>: the model's play area as a custom element, for a companion page or a course
// page: the view with its measures, the time controls and the chosen sliders, running on its own
// loop, in a shadow root of its own.
//
//   <script type="module" src="quadturn-sim.js"></script>
//   <quadturn-sim propulsion="100" bending="0.4" axial-shift="1" controls="bending,propulsion"></quadturn-sim>
//
// Attributes: the parameter table's control names (propulsion, bending, lateral-force,
// lateral-shift, axial-shift; in the control's unit, positive turning values turn left), read
// when the element starts and applied to the model whenever they change (the model moves to the
// new value at a bounded rate; a removed attribute is the default again); `controls`, the
// sliders shown (a comma list of control names; all five when absent, none when empty);
// `measures`, the measures shown under the view (speed, curvature, radius; all when absent);
// `speed`, the simulation speed (0.1, 0.25, 0.5, 1, 2, 4); `paused`; `projector`, the large,
// dark projector palette; `locale`, the language of its words and numbers (en, es, de, fr,
// zh-CN; when absent, the page's lang, then the browser's languages; a change rebuilds the
// element). A value that is not valid is never clamped or thrown: the element
// says so on its view, warns on the console (the attribute, its value, the valid range) and
// fires `quadturn-invalid`, and keeps the value it had (the default at the start).
//
// Events: `quadturn-ready` once the model runs, `quadturn-readout` with the model's readout a
// few times a second, `quadturn-invalid` with {attribute, value, message}. Properties:
// `ready` (a promise), `simulation` (the wasm Simulation, null before and after), `readout`,
// `playing`; methods `play()`, `pause()`, `reset()`.
//
// Every element on a page shares one wasm module (one init, one memory); each has its own
// Simulation, freed with its loop stopped when the element is removed from the page. The
// element is defined once the model has loaded, so its observed attributes are the parameter
// table's names. Its styles are linked stylesheets (play-area.css, quadturn-sim.css beside this
// file), so it works under a Content-Security-Policy with style-src 'self'; the wasm needs
// script-src 'wasm-unsafe-eval'.

import init, { Simulation, controlTable, parameterTable, frameLayout, parseControl } from './pkg/quadturn.js';
import { PlayArea, MEASURES } from './js/play/play-area.js';
import { startControls } from './js/controls/defaults.js';
import { SPEEDS } from './js/controls/url.js';
import { errorWords } from './js/controls/labels.js';
import { loadI18n, negotiate } from './js/i18n/i18n.js';
import { LOCALES, SOURCE } from './js/i18n/locales.js';

export const TAG = 'quadturn-sim';
const OPTIONS = ['controls', 'measures', 'speed', 'paused', 'projector', 'locale'];
// Each as `new URL('literal', import.meta.url)`, the form bundlers (Vite, webpack, Parcel) see
// and copy, so that the element imported from the package (`quadturn/element`) finds them.
const STYLES = [new URL('./play-area.css', import.meta.url).href, new URL('./quadturn-sim.css', import.meta.url).href];

/** The model, loaded once for every element (and shared with a page that loads it too). */
const model = init().then((wasm) => {
  const rows = controlTable();
  const bodyRows = parameterTable().filter((r) => r.group === 'body');
  return { memory: wasm.memory, rows, bodyRows, names: rows.map((r) => r.name), layout: frameLayout(), defaults: startControls(rows) };
});
let controlNames = [];

/** A comma list of names, each one of `valid`; null when absent; an Error when not valid. */
function nameList(attribute, text, valid) {
  if (text === null) return null;
  const names = text.split(',').map((s) => s.trim()).filter(Boolean);
  const bad = names.filter((n) => !valid.includes(n));
  if (bad.length) throw new Error(`invalid ${attribute} = '${text}': valid range is a comma list of ${valid.join(', ')}`);
  return names;
}

/** A stylesheet link that has loaded (or failed: the element still works, unstyled). */
function loaded(link) {
  return new Promise((resolve) => {
    if (link.sheet) resolve();
    link.addEventListener('load', resolve, { once: true });
    link.addEventListener('error', resolve, { once: true });
  });
}

export class QuadturnSim extends HTMLElement {
  static get observedAttributes() {
    return [...controlNames, ...OPTIONS];
  }

  #play = null;
  #model = null;
  #run = 0; // which start is current: a removal or a new start makes older ones stale
  #root;
  #message;
  #links;
  #starting = null;
  #ready;
  #settle;
  #readout = null;
  #invalid = new Map(); // attribute -> message, while its value is not valid
  #i18n = null; // the element's words (js/i18n), once its locale is known

  constructor() {
    super();
    const shadow = this.attachShadow({ mode: 'open' });
    this.#links = STYLES.map((href) => Object.assign(document.createElement('link'), { rel: 'stylesheet', href }));
    this.#message = Object.assign(document.createElement('p'), { className: 'qt-message', textContent: '…' });
    this.#message.setAttribute('role', 'status');
    this.#root = document.createElement('div');
    this.#root.setAttribute('role', 'group');
    shadow.append(...this.#links, this.#message, this.#root);
    this.#pending();
  }

  #pending() {
    this.#ready = new Promise((resolve, reject) => { this.#settle = { resolve, reject }; });
    this.#ready.catch(() => {}); // the element says why itself
  }

  /** Resolves once the model runs; rejects if it cannot start. */
  get ready() {
    return this.#ready;
  }

  /** The element's Simulation while it runs (null before it starts and once removed). */
  get simulation() {
    return this.#play?.sim ?? null;
  }

  /** The model's last readout (null before the first). */
  get readout() {
    return this.#readout;
  }

  get playing() {
    return this.#play?.loop.playing ?? false;
  }

  play() {
    this.#play?.loop.setPlaying(true);
  }

  pause() {
    this.#play?.loop.setPlaying(false);
  }

  /** The model from its start again, with the controls it has now. */
  reset() {
    this.#play?.reset();
  }

  connectedCallback() {
    this.#starting ??= this.#start().catch((e) => this.#fail(e));
  }

  disconnectedCallback() {
    // A move within the page disconnects and connects again at once: only a removal frees.
    queueMicrotask(() => {
      if (!this.isConnected) this.#stop();
    });
  }

  /** The element's locale: its `locale` attribute (reported when no shipped locale serves
   * it), then its page's lang, then the browser's languages, then English. */
  #locale() {
    const own = this.getAttribute('locale');
    if (own !== null) {
      const code = negotiate([own.trim()]);
      if (code) {
        this.#invalid.delete('locale');
        return code;
      }
      this.#report('locale', own, `invalid locale = '${own}': valid range is one of ${LOCALES.map((l) => l.code).join(', ')}`);
    } else {
      this.#invalid.delete('locale');
    }
    const lang = this.closest('[lang]')?.getAttribute('lang') ?? '';
    return negotiate([lang, ...(navigator.languages ?? [navigator.language])]) ?? SOURCE;
  }

  async #start() {
    const run = ++this.#run;
    this.#i18n = await loadI18n(this.#locale());
    if (run !== this.#run) return;
    const i18n = this.#i18n;
    this.#root.lang = i18n.locale;
    this.#root.dir = i18n.dir;
    this.#message.lang = i18n.locale;
    this.#message.textContent = i18n.t('app.loading');
    const m = await model;
    await Promise.all(this.#links.map(loaded));
    if (!this.isConnected || run !== this.#run) return;
    this.#model = m;
    this.#root.setAttribute('aria-label', this.getAttribute('aria-label') ?? i18n.t('element.label'));
    const start = { ...m.defaults };
    for (const name of m.names) {
      const v = this.#control(name, this.getAttribute(name));
      if (v !== null) start[name] = v;
    }
    const shown = this.#option('controls', () => nameList('controls', this.getAttribute('controls'), m.names)) ?? m.names;
    this.#message.hidden = true;
    this.#play = new PlayArea(this.#root, {
      Simulation,
      memory: m.memory,
      layout: m.layout,
      rows: m.rows,
      bodyRows: m.bodyRows,
      start,
      shown,
      compact: true,
      i18n,
      hooks: {
        readout: (r) => {
          this.#readout = r;
          this.dispatchEvent(new CustomEvent('quadturn-readout', { detail: r, bubbles: true }));
        },
      },
    });
    for (const name of ['measures', 'speed', 'paused', 'projector']) this.#applyOption(name);
    this.#showInvalid();
    this.#settle.resolve();
    this.dispatchEvent(new CustomEvent('quadturn-ready', { detail: null, bubbles: true }));
  }

  #fail(e) {
    const why = String(e?.message ?? e);
    this.#message.textContent = this.#i18n ? this.#i18n.t('app.failed', { why }) : why;
    this.#message.hidden = false;
    console.error(`<${TAG}> The model could not start: ${why}`);
    this.#settle.reject(e);
  }

  /** Stop the loop and free the Simulation; connected again, the element starts anew. */
  #stop() {
    if (this.#starting === null) return;
    this.#starting = null;
    this.#run++;
    if (this.#play) {
      this.#play.destroy();
      this.#play = null;
    }
    this.#readout = null;
    this.#message.textContent = this.#i18n?.t('app.loading') ?? '…';
    this.#message.hidden = false;
    this.#pending();
  }

  attributeChangedCallback(name, old, value) {
    if (!this.#play || old === value) return; // before the start, the start reads them all
    if (name === 'locale') {
      // Every word and number anew: the element starts again (its attributes kept).
      this.#stop();
      this.connectedCallback();
      return;
    }
    if (controlNames.includes(name)) {
      const v = value === null ? this.#defaultOf(name) : this.#control(name, value);
      if (v !== null) {
        try {
          this.#play.setExact({ [name]: v });
        } catch (e) {
          this.#report(name, value, String(e.message ?? e));
        }
      }
    } else {
      this.#applyOption(name);
    }
    this.#showInvalid();
  }

  #defaultOf(name) {
    this.#invalid.delete(name);
    return this.#model.defaults[name];
  }

  /** A control's value from its attribute text (null when absent or not valid, reported). */
  #control(name, text) {
    if (text === null) return null;
    try {
      const v = parseControl(name, text);
      this.#invalid.delete(name);
      return v;
    } catch (e) {
      this.#report(name, text, String(e.message ?? e));
      return null;
    }
  }

  /** read() for an option (null when the attribute is absent); when it is not valid, the
   * error reported and undefined returned: the option stays as it was. */
  #option(name, read) {
    try {
      const v = read();
      this.#invalid.delete(name);
      return v;
    } catch (e) {
      this.#report(name, this.getAttribute(name), e.message);
      return undefined;
    }
  }

  #applyOption(name) {
    const play = this.#play;
    const text = this.getAttribute(name);
    if (name === 'controls') {
      const shown = this.#option(name, () => nameList(name, text, controlNames));
      if (shown !== undefined) play.setShown(shown ?? controlNames);
    } else if (name === 'measures') {
      const shown = this.#option(name, () => nameList(name, text, MEASURES));
      if (shown !== undefined) play.showMeasures(shown ?? MEASURES);
    } else if (name === 'speed') {
      const speed = this.#option(name, () => {
        if (text !== null && !SPEEDS.includes(text.trim())) throw new Error(`invalid speed = '${text}': valid range is one of ${SPEEDS.join(', ')}`);
        return text === null ? 1 : Number(text);
      });
      if (speed !== undefined) play.setSpeed(speed);
    } else if (name === 'paused') {
      play.loop.setPlaying(text === null);
    } else if (name === 'projector') {
      play.setContrast(text !== null);
    }
  }

  /** A value that is not valid: on the console (named, with what is valid) and as an event now,
   * on the view until it is valid again or the message is closed. */
  #report(attribute, value, message) {
    this.#invalid.set(attribute, message);
    console.warn(`<${TAG}> ${message}; the element keeps the value it had.`);
    this.dispatchEvent(new CustomEvent('quadturn-invalid', { detail: { attribute, value, message }, bubbles: true }));
  }

  #showInvalid() {
    const messages = [...this.#invalid.values()];
    // On the view in words; the event and the console keep the model's own message.
    const i18n = this.#i18n;
    this.#play?.notice(messages.length ? i18n.t('element.notUsed', { errors: messages.map((m) => errorWords(i18n, m)).join('; ') }) : '');
  }
}

model.then(
  (m) => {
    controlNames = m.names;
    customElements.define(TAG, QuadturnSim);
  },
  (e) => {
    // Defined all the same, so each element says that the model could not start.
    customElements.define(TAG, QuadturnSim);
    console.error(`<${TAG}>: the model could not load: ${e?.message ?? e}`);
  },
);
