// A short guided tour of the paper's claims (steps.js): the claim in a sentence, what to look
// at, and "Show me", which puts the model in that regime from its settled gait (the start-up
// run off-screen) and, for a comparison, a ghost of the rival beside it at the same moment.
// Both sets of measures stand side by side in the panel, and the comparison is worded from what
// the model measures, never from a number written here. The last step asks the class to
// predict, sets the model up paused and, once it has run, says what it did. Each step that
// stands for statements of `quadturn claims` says what the model's full sweep found for them
// (claims.js), from the file the page ships.

import { STEPS } from './steps.js';
import { TURNING } from '../controls/labels.js';
import { radiusText, verdictText } from '../play/measures.js';
import { SOURCE } from '../i18n/locales.js';
import { loadClaims, sweepVerdict } from './claims.js';

/** A turn this much sharper than its rival (curvature ratio) reads as sharper. */
const SHARPER = 1.05;
const UNITS = { propulsion: 'dyn', bending: 'rad', 'lateral-force': 'dyn', 'lateral-shift': 'cm', 'axial-shift': 'cm' };
const DIGITS = { propulsion: 0, bending: 2, 'lateral-force': 0, 'lateral-shift': 2, 'axial-shift': 2 };

/** A control in words, as its slider shows it: "bend the body 0.50 rad left". */
function controlText(i18n, name, v) {
  const value = i18n.qty(name === 'axial-shift' ? v : Math.abs(v), DIGITS[name], UNITS[name]);
  const side = !TURNING.includes(name) || v === 0 ? 'none' : v < 0 ? 'right' : 'left';
  return i18n.t(`tour.control.${name}`, { value, side });
}

/** The turning controls that are on, in words (or "no turn"). */
const turningText = (i18n, c) => {
  const on = TURNING.filter((n) => c[n] !== 0).map((n) => controlText(i18n, n, c[n]));
  return on.length ? i18n.list(on) : i18n.t('tour.noTurn');
};

/** A readout's verdict, for a sentence (a fall's reason is on the view, once). */
function said(i18n, r) {
  return r.failure ? i18n.t('tour.fell') : verdictText(i18n, r);
}

const steadyTurn = (r) => !r.failure && r.state === 'turning';

/** The comparison a step's claim makes, judged from the two readouts: a key that changes only
 * when what it says changes (so the status line does not chatter), and word(i18n), its words. */
export function comparison(model, ghost) {
  const as = (key, words) => ({ key, word: (i18n) => i18n.t(...words(i18n)) });
  if (!ghost) {
    const straight = !model.failure && model.state === 'straight';
    return as(model.state, (i18n) => (straight
      ? ['tour.measured.straight', { curvature: i18n.qty(model.curvature, 3, '/cm') }]
      : ['tour.measured.noClaim', { state: said(i18n, model) }]));
  }
  if (!steadyTurn(model)) return as(`m:${model.state}`, (i18n) => ['tour.measured.noClaim', { state: said(i18n, model) }]);
  if (!steadyTurn(ghost)) {
    return as(`g:${ghost.state}`, (i18n) => ['tour.measured.ghostUnsteady', { radius: radiusText(i18n, model.radius), state: said(i18n, ghost) }]);
  }
  // Worded once, when both are judged; the table under it shows their radii as they go on.
  const ratio = model.curvature / ghost.curvature;
  if (ratio >= SHARPER) return as('sharper', (i18n) => ['tour.measured.sharper', { ratio: i18n.num(ratio, 1) }]);
  return as('not', () => ['tour.measured.not', {}]);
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
   *   readout of a settled run of those controls, off-screen; readouts() -> {model, ghost};
   *   i18n, the words (a step's are tour.ID.title, .claim, .look, .rival in the string tables)
   */
  constructor(root, { presets, show, setUp, measure, readouts, i18n }) {
    this.$ = (id) => root.querySelector(`#${id}`);
    Object.assign(this, { show, setUp, measure, readouts, i18n });
    this.steps = STEPS.map((s) => {
      const preset = presets.find((p) => p.id === (s.preset ?? s.predict?.from));
      return preset ? { ...s, regime: preset } : null;
    }).filter(Boolean);
    this.i = 0;
    this.shown = null; // the step whose regime is on the model
    this.said = null; // the key of the result as last worded
    this.low = null; // the prediction step's low-speed turn
    this.claims = null; // the full sweep's verdicts (claims.js), once loaded; null without them
    this.$('tour-prev').addEventListener('click', () => this.go(this.i - 1));
    this.$('tour-next').addEventListener('click', () => this.go(this.i + 1));
    this.$('tour-show').addEventListener('click', () => this.run());
    this.go(0);
    loadClaims().then((claims) => {
      this.claims = claims;
      this.sweep();
    });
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
    const i18n = this.i18n;
    this.$('tour-count').textContent = i18n.t('tour.count', { n: this.i + 1, steps: this.steps.length });
    this.$('tour-title').textContent = i18n.t(`tour.${s.id}.title`);
    // The prediction's words name its preset's bend and the set-up's leg force.
    const args = s.predict ? {
      bending: i18n.qty(s.regime.controls.bending, 2, 'rad', { trim: true }),
      propulsion: i18n.qty(this.setUpControls(s).propulsion, 0, 'dyn'),
    } : {};
    this.$('tour-claim').textContent = i18n.t(`tour.${s.id}.claim`, args);
    this.sweep();
    this.$('tour-watch').textContent = i18n.t('tour.look', { look: i18n.t(`tour.${s.id}.look`, args) });
    this.$('tour-show').textContent = i18n.t(s.predict ? 'tour.setUp' : 'tour.show');
    this.$('tour-result').textContent = '';
    this.$('tour-compare').hidden = true;
    this.$('tour-shared').textContent = '';
    this.predictForm(s.predict);
    this.$('tour-prev').disabled = this.i === 0;
    this.$('tour-next').disabled = this.i === this.steps.length - 1;
  }

  /** The full sweep's verdict on the step's statements, when the page has it; in English, on
   * demand (the info button), each statement's words in the paper, the rule and what was
   * measured: the CLI's English, which a translated page does not show. */
  sweep() {
    const box = this.$('tour-sweep');
    const found = sweepVerdict(this.claims, this.step.claims);
    this.$('tour-sweep-info').hidePopover?.();
    box.hidden = !found;
    if (!found) return;
    const i18n = this.i18n;
    i18n.render(this.$('tour-sweep-line'), 'tour.sweep', { verdict: found.verdict });
    const english = i18n.locale === SOURCE;
    this.$('tour-sweep-about').hidden = !english;
    const list = this.$('tour-sweep-statements');
    list.replaceChildren();
    if (!english) return;
    for (const c of found.statements) {
      const dl = document.createElement('dl');
      const row = (label, key, args) => {
        const dt = document.createElement('dt');
        const dd = document.createElement('dd');
        dt.textContent = i18n.t(label);
        if (key) i18n.render(dd, key, args);
        else dd.textContent = args;
        dl.append(dt, dd);
      };
      row('tour.sweep.id', 'tour.sweep.statement', c);
      row('tour.sweep.paper', 'tour.sweep.quote', c);
      row('tour.sweep.rule', null, c.rule);
      row('tour.sweep.measured', null, c.measured);
      list.append(dl);
    }
  }

  predictForm(p) {
    const box = this.$('tour-predict');
    box.hidden = !p;
    const list = this.$('tour-options');
    list.replaceChildren();
    if (!p) return;
    this.$('tour-question').textContent = this.i18n.t('tour.predict.question');
    for (const o of p.options) {
      const label = document.createElement('label');
      const input = Object.assign(document.createElement('input'), { type: 'radio', name: 'tour-answer', value: o.id, id: `tour-answer-${o.id}` });
      label.append(input, ' ', this.i18n.t(`tour.predict.${o.id}`));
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
      this.$('tour-result').textContent = this.i18n.t('tour.predict.setUp');
      this.table(controls, null);
      return;
    }
    const rival = s.rival ? { controls: { ...s.regime.controls, ...s.rival.controls }, label: this.i18n.t(`tour.${s.id}.rival`) } : null;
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
    const i18n = this.i18n;
    this.$('tour-model-controls').textContent = turningText(i18n, model);
    if (ghost) this.$('tour-ghost-controls').textContent = turningText(i18n, ghost);
    const shared = i18n.list(['propulsion', 'axial-shift'].map((n) => controlText(i18n, n, model[n])));
    this.$('tour-shared').textContent = i18n.t('tour.shared', { who: ghost ? 'both' : 'model', controls: shared });
  }

  /** The measures of the model and the ghost, and the comparison in words (a few times a second). */
  update() {
    if (!this.shown) return;
    const { model, ghost } = this.readouts();
    const i18n = this.i18n;
    // A radius for a steady turn only; otherwise what the gait is, in its words.
    const cells = (who, r) => {
      if (!r) return;
      this.set(`tour-${who}-speed`, i18n.qty(r.speed, 2, 'cm/s'));
      this.set(`tour-${who}-radius`, r.failure ? '–' : r.state === 'turning' ? radiusText(i18n, r.radius) : r.state === 'straight' ? i18n.t('measure.straight') : said(i18n, r));
    };
    cells('model', model);
    const s = this.shown;
    if (s.predict) {
      const got = outcome(model, this.low);
      const key = got ?? (!model.failure && model.state === 'not_steady' ? 'unsteady' : null);
      if (key && key !== this.said) {
        this.said = key;
        const chosen = s.predict.options.find((o) => o.id === this.answer());
        let did = i18n.t('tour.did.unsteady', { state: said(i18n, model) });
        if (model.failure) did = i18n.t('tour.did.fell', { time: i18n.qty(model.failure.time, 1, 's') });
        else if (got) did = i18n.t('tour.did.turned', { radius: radiusText(i18n, model.radius), low: radiusText(i18n, this.low.radius), got });
        const verdict = chosen ? i18n.t('tour.did.predicted', { answer: i18n.t(`tour.predict.${chosen.id}`), right: chosen.id === got ? 'yes' : 'no' }) : '';
        this.$('tour-result').textContent = i18n.t('tour.did', { did, verdict });
      }
      return;
    }
    cells('ghost', s.rival ? ghost : null);
    const c = comparison(model, s.rival ? ghost : null);
    if (c.key !== this.said) {
      this.said = c.key;
      this.$('tour-result').textContent = c.word(i18n);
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
