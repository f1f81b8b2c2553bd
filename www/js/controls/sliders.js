// The sliders: built from the model's parameter table (so their ranges, steps and units are the
// model's own), with plain labels, a short hint and the detail (symbol, unit, range, the
// paper's name) behind an info button, and the turn direction, in the words of the locale.
// Each turning slider has an "against the turn" box: the paper's future work, antagonistic
// configurations, sets a strategy with the sign opposite to the turn direction.
//
// Everything is looked up inside the element given (`root`), never in the rest of the page.

import { TERMS, TURNING, rangeWords } from './labels.js';

function digits(step) {
  return Math.max(0, Math.min(3, Math.ceil(-Math.log10(step))));
}

/** The model's turn direction (Controls::turn_sign): the sign of the first non-zero of bending,
 * lateral force and lateral shift; 0 when all are zero. */
export function turnSign(controls) {
  const first = TURNING.map((n) => controls[n]).find((v) => Number.isFinite(v) && v !== 0);
  return first === undefined ? 0 : Math.sign(first);
}

function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') e.className = v;
    else e.setAttribute(k, v);
  }
  e.append(...children);
  return e;
}

const SLOP = 8; // CSS px a finger moves before the move counts as a pan or a drag

/**
 * Touch on a slider: a sideways drag moves it, a tap sets it where tapped, and a vertical pan
 * scrolls the page and leaves it alone. (Chromium's own range input jumps to the finger as soon
 * as it touches, so a swipe meant to scroll would change the value.) On touch screens the input
 * itself takes no pointer (style.css); its row does, with touch-action: pan-y.
 */
function touchDrag(row, input) {
  let g = null;
  const setFrom = (x) => {
    const r = input.getBoundingClientRect();
    const thumb = 8;
    const f = Math.min(1, Math.max(0, (x - r.left - thumb) / Math.max(1, r.width - 2 * thumb)));
    const min = Number(input.min);
    const max = Number(input.max);
    const step = Number(input.step);
    const v = Math.min(max, Math.max(min, min + Math.round((f * (max - min)) / step) * step));
    const text = String(+v.toFixed(6));
    if (input.value === text) return;
    input.value = text;
    input.dispatchEvent(new Event('input', { bubbles: true }));
  };
  row.addEventListener('pointerdown', (e) => {
    if (e.pointerType !== 'touch' || input.disabled || e.target !== row && e.target !== input) return;
    g = { id: e.pointerId, x0: e.clientX, y0: e.clientY, dragging: false };
  });
  row.addEventListener('pointermove', (e) => {
    if (!g || e.pointerId !== g.id) return;
    const dx = e.clientX - g.x0;
    const dy = e.clientY - g.y0;
    if (!g.dragging && Math.abs(dx) >= SLOP && Math.abs(dx) > Math.abs(dy)) {
      g.dragging = true;
      input.focus({ preventScroll: true });
    }
    if (g.dragging) setFrom(e.clientX);
  });
  row.addEventListener('pointerup', (e) => {
    if (!g || e.pointerId !== g.id) return;
    const still = Math.hypot(e.clientX - g.x0, e.clientY - g.y0) < SLOP;
    if (g.dragging || still) {
      input.focus({ preventScroll: true });
      setFrom(e.clientX);
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }
    g = null;
  });
  // A vertical pan: the browser scrolls and takes the pointer; the slider keeps its value.
  row.addEventListener('pointercancel', () => { g = null; });
}

/** The body's symbols a control's words use ("|s| < h"), each defined: [symbol, words]. */
function terms(i18n, text, bodyRows) {
  return bodyRows
    .filter((b) => TERMS.includes(b.symbol) && new RegExp(`(^|[^A-Za-z_])${b.symbol}([^A-Za-z_]|$)`).test(text))
    .map((b) => [b.symbol, i18n.t('control.term', { words: i18n.t(`term.${b.symbol}`), value: i18n.qty(b.default, 6, b.unit, { trim: true }) })]);
}

export class ControlPanel {
  /**
   * @param {HTMLElement} root holds a `.turn` fieldset (radios #turn-left, #turn-right) and a
   *   `.sliders` container
   * @param {object[]} rows the controls' parameter-table rows (name, symbol, unit, min, max,
   *   step, doc, ...)
   * @param {object} o onChange(controls) with signed values, on every change by hand; shown: the
   *   names of the sliders to show (the others keep their values, out of sight); bodyRows: the
   *   body's rows of the parameter table, to define the symbols the details use; i18n: the
   *   words (js/i18n)
   */
  constructor(root, rows, { onChange, shown = rows.map((r) => r.name), bodyRows = [], i18n }) {
    this.root = root;
    this.i18n = i18n;
    this.rows = rows;
    this.bodyRows = bodyRows;
    this.onChange = onChange;
    this.inputs = {};
    this.outputs = {};
    this.against = {}; // the turning sliders' "against the turn" boxes
    this.wraps = {};
    this.left = root.querySelector('#turn-left');
    this.rightBox = root.querySelector('#turn-right');
    const box = root.querySelector('.sliders');
    for (const row of rows) box.append(this.build(row));
    this.setShown(shown);
    for (const radio of [this.left, this.rightBox]) {
      radio.addEventListener('change', () => {
        for (const name of TURNING) this.show(name);
        this.onChange(this.values());
      });
    }
  }

  /** Show these sliders (names), and the turn direction if one of them turns; the others keep
   * their values, out of sight. */
  setShown(shown) {
    for (const row of this.rows) this.wraps[row.name].hidden = !shown.includes(row.name);
    this.root.querySelector('.turn').hidden = !shown.some((n) => TURNING.includes(n));
  }

  build(row) {
    const i18n = this.i18n;
    const words = (part) => i18n.t(`control.${row.name}.${part}`);
    const id = `ctl-${row.name}`;
    const turning = TURNING.includes(row.name);
    const min = turning ? 0 : row.min;
    const max = row.maxExclusive ? row.max - row.step : row.max;
    const out = el('output', { id: `${id}-value`, 'for': id });
    const input = el('input', { type: 'range', id, min: String(min), max: String(max), step: String(row.step), 'aria-describedby': `${id}-doc` });
    const range = rangeWords(i18n, row);
    const model = words('doc');
    const info = el('div', { id: `${id}-info`, class: 'info-pop', popover: 'auto', role: 'dialog', 'aria-label': i18n.t('control.about', { name: words('name') }) },
      el('h3', {}, i18n.t('control.heading', { label: words('label'), word: words('word') })),
      el('p', {}, words('more')),
      el('dl', {},
        el('dt', {}, i18n.t('control.inPaper')), el('dd', {}, i18n.t('control.paperName', { paper: words('paper'), symbol: row.symbol })),
        el('dt', {}, i18n.t('control.unitRange')), el('dd', {}, turning
          ? i18n.t('control.rangeTurning', { unit: row.unit, max: i18n.num(row.max, 6, { trim: true }), range })
          : i18n.t('control.range', { unit: row.unit, range })),
        el('dt', {}, i18n.t('control.model')), el('dd', {}, model),
        ...terms(i18n, model, this.bodyRows).flatMap(([symbol, text]) => [el('dt', {}, symbol), el('dd', {}, text)])),
      el('button', { type: 'button', popovertarget: `${id}-info`, popovertargetaction: 'hide', class: 'close' }, i18n.t('common.close')));
    const infoButton = el('button', { type: 'button', id: `${id}-about`, class: 'info', popovertarget: `${id}-info`, 'aria-label': i18n.t('control.aboutButton', { name: words('name') }) }, 'i');
    const wrap = el('div', { class: 'slider', 'data-control': row.name },
      el('div', { class: 'slider-head' }, el('label', { for: id }, words('label'), ' ', el('span', { class: 'word' }, i18n.t('control.word', { word: words('word') }))), infoButton, out),
      el('div', { class: 'slider-row' }, input),
      el('p', { class: 'doc', id: `${id}-doc` }, words('short')),
      info);
    this.wraps[row.name] = wrap;
    touchDrag(wrap.querySelector('.slider-row'), input);
    input.addEventListener('input', () => {
      this.show(row.name);
      this.onChange(this.values());
    });
    if (turning) {
      // A native checkbox inside its label: Tab reaches it, Space toggles it, and its name
      // says which control it belongs to.
      const check = el('input', { type: 'checkbox', id: `${id}-against` });
      check.addEventListener('change', () => {
        this.show(row.name);
        this.onChange(this.values());
      });
      wrap.querySelector('.slider-row').append(el('label', { class: 'against' }, check,
        el('span', { class: 'visually-hidden' }, `${words('name')} `), i18n.t('control.against')));
      this.against[row.name] = check;
    }
    this.inputs[row.name] = input;
    this.outputs[row.name] = out;
    return wrap;
  }

  right() {
    return this.rightBox.checked;
  }

  /** A signed value as this control's slider would take it: on its step (away from 0 toward
   * the nearest), within its range. */
  snap(name, v) {
    const input = this.inputs[name];
    const step = Number(input.step);
    const mag = Math.min(Number(input.max), Math.max(0, Math.round(Math.abs(v) / step) * step));
    return mag === 0 ? 0 : Math.sign(v) * Number(mag.toFixed(6));
  }

  /** +1 or -1: the sign a turning control takes, from the turn direction and its box. */
  sign(name) {
    return (this.right() ? -1 : 1) * (this.against[name]?.checked ? -1 : 1);
  }

  /** Signed control values: a turning one is negative toward the right, whether that is the
   * turn direction or against it. */
  values() {
    const c = {};
    for (const row of this.rows) {
      const v = Number(this.inputs[row.name].value);
      c[row.name] = TURNING.includes(row.name) ? this.sign(row.name) * v : v;
    }
    return c;
  }

  /**
   * Show signed control values on the sliders; names left out keep their values. The turn
   * direction follows the model's rule (the sign of the first non-zero turning control, of
   * all of them after this change; unchanged when all are zero), and a control whose sign
   * differs from it is set against the turn.
   */
  set(controls) {
    const now = this.values();
    const next = Object.fromEntries(TURNING.map((n) => [n, controls[n] ?? now[n]]));
    const turn = turnSign(next);
    if (turn !== 0) (turn < 0 ? this.rightBox : this.left).checked = true;
    const right = this.right();
    for (const row of this.rows) {
      if (TURNING.includes(row.name)) {
        // Every turning control, given or not: a new turn direction must not flip the ones
        // left out. A zero has no side: its box is cleared, so that a preset or a link never
        // leaves a slider silently reversed.
        const v = next[row.name];
        this.inputs[row.name].value = String(Math.abs(v));
        this.against[row.name].checked = v !== 0 && (v < 0) !== right;
      } else if (controls[row.name] !== undefined) {
        this.inputs[row.name].value = String(controls[row.name]);
      }
    }
    for (const row of this.rows) this.show(row.name);
  }

  /** Back to the turn direction left and the given values (Reset all). */
  reset(controls) {
    this.left.checked = true;
    for (const name of TURNING) this.against[name].checked = false;
    this.set(controls);
  }

  show(name) {
    const row = this.rows.find((r) => r.name === name);
    const input = this.inputs[name];
    const v = Number(input.value);
    const value = this.i18n.qty(v, digits(row.step), row.unit);
    const turning = TURNING.includes(name) && v !== 0;
    const side = !turning ? 'none' : this.sign(name) < 0 ? 'right' : 'left';
    const text = this.i18n.t('control.value', { value, side, against: turning && this.against[name].checked ? 'yes' : 'no' });
    if (this.outputs[name].textContent !== text) this.outputs[name].textContent = text;
    input.setAttribute('aria-valuetext', text);
  }
}
