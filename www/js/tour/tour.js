// A short guided tour of the paper's claims (steps.js): the claim in a sentence, what to look
// at, and "Show me", which puts the model in that regime from its settled gait (the start-up
// run off-screen) and, for a comparison, a ghost of the rival beside it at the same moment.
// Both sets of measures stand side by side in the panel, and the comparison is worded from what
// the model measures, never from a number written here. The last step asks the class to
// predict, sets the model up paused and, once it has run, says what it did.

import { STEPS } from './steps.js';
import { CONTROL_WORDS, TURNING } from '../controls/labels.js';
import { fmt, radiusText, verdictText } from '../play/measures.js';

/** A turn this much sharper than its rival (curvature ratio) reads as sharper. */
const SHARPER = 1.05;
const UNITS = { propulsion: 'dyn', bending: 'rad', 'lateral-force': 'dyn', 'lateral-shift': 'cm', 'axial-shift': 'cm' };
const DIGITS = { propulsion: 0, bending: 2, 'lateral-force': 0, 'lateral-shift': 2, 'axial-shift': 2 };

/** A control in words, as its slider shows it: "bend the body 0.50 rad left". */
function controlText(name, v) {
  if (name === 'axial-shift') return `paws landing ${fmt(v, DIGITS[name], UNITS[name])} further back`;
  const side = TURNING.includes(name) && v !== 0 ? (v < 0 ? ' right' : ' left') : '';
  return `${CONTROL_WORDS[name].label.toLowerCase()} ${fmt(Math.abs(v), DIGITS[name], UNITS[name])}${side}`;
}

/** The turning controls that are on, in words (or "no turn"). */
const turningText = (c) => TURNING.filter((n) => c[n] !== 0).map((n) => controlText(n, c[n])).join(', ') || 'no turn';

/** A readout's verdict, lower case, for a sentence (a fall's reason is on the view, once). */
function said(r) {
  if (r.failure) return 'fell';
  const v = verdictText(r);
  return v.charAt(0).toLowerCase() + v.slice(1);
}

const steadyTurn = (r) => !r.failure && r.state === 'turning';

/** The comparison a step's claim makes, worded from the two readouts; and a key that changes
 * only when what it says changes (so the status line does not chatter). */
export function comparison(model, ghost) {
  if (!ghost) {
    const straight = !model.failure && model.state === 'straight';
    return { key: model.state, text: straight ? `Measured: walking straight, curvature ${fmt(model.curvature, 3, '/cm')}.` : `Measured: the model is ${said(model)}, so it does not show the claim here.` };
  }
  if (!steadyTurn(model)) return { key: `m:${model.state}`, text: `Measured: the model is ${said(model)}, so it does not show the claim here.` };
  const mine = radiusText(model.radius);
  if (!steadyTurn(ghost)) return { key: `g:${ghost.state}`, text: `Measured: the model turns steadily, radius ${mine}; the ghost is ${said(ghost)}.` };
  // Worded once, when both are judged; the table under it shows their radii as they go on.
  const ratio = model.curvature / ghost.curvature;
  if (ratio >= SHARPER) return { key: 'sharper', text: `Measured: the model turns ${ratio.toFixed(1)} times as sharply as the ghost (their radii below).` };
  return { key: 'not', text: 'Measured: the ghost turns as sharply or more (their radii below): here the model does not show the claim.' };
}

/** What the model did in the prediction step: an option's id, or null when it did none of them
 * (yet). `low` is the settled turn of the low-speed step it is measured against. */
export function outcome(r, low) {
  if (r.failure) return 'fall';
  if (r.state !== 'turning' || !low || !Number.isFinite(low.curvature)) return null;
  return r.curvature >= low.curvature ? 'sharper' : 'less';
}

export class Tour {
  /**
   * @param {HTMLElement} root the tour's panel
   * @param {object} o presets (the model's list); show(controls, rival) puts the model in a
   *   regime from its settled gait, with a ghost of `rival` = {controls, label} or none;
   *   setUp(controls) puts it at its start, paused, with no ghost; measure(controls) -> the
   *   readout of a settled run of those controls, off-screen; readouts() -> {model, ghost}
   */
  constructor(root, { presets, show, setUp, measure, readouts }) {
    this.$ = (id) => root.querySelector(`#${id}`);
    Object.assign(this, { show, setUp, measure, readouts });
    this.steps = STEPS.map((s) => {
      const preset = presets.find((p) => p.id === (s.preset ?? s.predict?.from));
      return preset ? { ...s, regime: preset } : null;
    }).filter(Boolean);
    this.i = 0;
    this.shown = null; // the step whose regime is on the model
    this.said = null; // the key of the result as last worded
    this.low = null; // the prediction step's low-speed turn
    this.$('tour-prev').addEventListener('click', () => this.go(this.i - 1));
    this.$('tour-next').addEventListener('click', () => this.go(this.i + 1));
    this.$('tour-show').addEventListener('click', () => this.run());
    this.go(0);
  }

  get step() {
    return this.steps[this.i];
  }

  /** The prediction step's controls: its preset's with `set` over them. */
  setUpControls(s) {
    return { ...s.regime.controls, ...s.predict.set };
  }

  go(i) {
    this.i = Math.max(0, Math.min(this.steps.length - 1, i));
    const s = this.step;
    this.shown = null;
    this.said = null;
    this.$('tour-count').textContent = `Step ${this.i + 1} of ${this.steps.length}`;
    this.$('tour-title').textContent = s.title;
    const args = s.predict ? { from: s.regime.controls, controls: this.setUpControls(s) } : null;
    this.$('tour-claim').textContent = typeof s.claim === 'function' ? s.claim(args) : s.claim;
    this.$('tour-watch').textContent = `What to look for: ${typeof s.look === 'function' ? s.look(args) : s.look}`;
    this.$('tour-show').textContent = s.predict ? 'Set it up' : 'Show me';
    this.$('tour-result').textContent = '';
    this.$('tour-compare').hidden = true;
    this.$('tour-shared').textContent = '';
    this.predictForm(s.predict);
    this.$('tour-prev').disabled = this.i === 0;
    this.$('tour-next').disabled = this.i === this.steps.length - 1;
  }

  predictForm(p) {
    const box = this.$('tour-predict');
    box.hidden = !p;
    const list = this.$('tour-options');
    list.replaceChildren();
    if (!p) return;
    this.$('tour-question').textContent = p.question;
    for (const o of p.options) {
      const label = document.createElement('label');
      const input = Object.assign(document.createElement('input'), { type: 'radio', name: 'tour-answer', value: o.id, id: `tour-answer-${o.id}` });
      label.append(input, ` ${o.text}`);
      list.append(label);
    }
  }

  answer() {
    return this.$('tour-options').querySelector('input:checked')?.value ?? null;
  }

  /** "Show me" (or the prediction's "Set it up"). */
  run() {
    const s = this.step;
    this.said = null;
    if (s.predict) {
      const controls = this.setUpControls(s);
      this.low = this.measure(s.regime.controls);
      this.setUp(controls);
      this.shown = s;
      this.$('tour-result').textContent = 'Set up at its start and paused. Choose an answer, then press Play under the view.';
      this.table(controls, null);
      return;
    }
    const rival = s.rival ? { controls: { ...s.regime.controls, ...s.rival.controls }, label: s.rival.label } : null;
    this.show(s.regime.controls, rival);
    this.shown = s;
    this.table(s.regime.controls, rival?.controls ?? null);
    this.update();
  }

  /** The table's controls: what differs per column, and what both share under it. */
  table(model, ghost) {
    this.$('tour-compare').hidden = false;
    this.$('tour-col-ghost').hidden = !ghost;
    for (const id of ['tour-ghost-speed', 'tour-ghost-radius']) this.$(id).hidden = !ghost;
    this.$('tour-model-controls').textContent = turningText(model);
    if (ghost) this.$('tour-ghost-controls').textContent = turningText(ghost);
    const shared = ['propulsion', 'axial-shift'].map((n) => controlText(n, model[n])).join(', ');
    this.$('tour-shared').textContent = `${ghost ? 'Both' : 'The model'}: ${shared}.`;
  }

  /** The measures of the model and the ghost, and the comparison in words (a few times a second). */
  update() {
    if (!this.shown) return;
    const { model, ghost } = this.readouts();
    // A radius for a steady turn only; otherwise what the gait is, in its words.
    const cells = (who, r) => {
      if (!r) return;
      this.set(`tour-${who}-speed`, fmt(r.speed, 2, 'cm/s'));
      this.set(`tour-${who}-radius`, r.failure ? '–' : r.state === 'turning' ? radiusText(r.radius) : r.state === 'straight' ? 'straight' : said(r));
    };
    cells('model', model);
    const s = this.shown;
    if (s.predict) {
      const got = outcome(model, this.low);
      const key = got ?? (!model.failure && model.state === 'not_steady' ? 'unsteady' : null);
      if (key && key !== this.said) {
        this.said = key;
        const chosen = s.predict.options.find((o) => o.id === this.answer());
        let did = `It walked on, but ${said(model)}.`;
        if (model.failure) did = `It tipped over after ${model.failure.time.toFixed(1)} s.`;
        else if (got) did = `It turned steadily with radius ${radiusText(model.radius)}, against ${radiusText(this.low.radius)} at low speed: ${got === 'sharper' ? 'as sharply or more' : 'less sharply'}.`;
        const verdict = chosen ? ` You predicted "${chosen.text}": ${chosen.id === got ? 'right' : 'the model did otherwise'}.` : '';
        this.$('tour-result').textContent = `${did}${verdict}`;
      }
      return;
    }
    cells('ghost', s.rival ? ghost : null);
    const c = comparison(model, s.rival ? ghost : null);
    if (c.key !== this.said) {
      this.said = c.key;
      this.$('tour-result').textContent = c.text;
    }
  }

  set(id, text) {
    const el = this.$(id);
    if (el.textContent !== text) el.textContent = text;
  }

  /** The first step again, nothing shown (Reset all). */
  reset() {
    this.go(0);
  }
}
