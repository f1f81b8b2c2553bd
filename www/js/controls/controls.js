// The controls: sliders built from the model's parameter table (so their ranges and units are
// the model's own), the turn direction, presets, transport buttons, view options, shortcuts.
// Each turning slider has an "against the turn" box: the paper's future work, antagonistic
// configurations, sets a strategy with the sign opposite to the turn direction.

const TURNING = ['bending', 'lateral-force', 'lateral-shift'];
const LABELS = {
  propulsion: 'Propulsion',
  bending: 'Body bending',
  'lateral-force': 'Lateral force',
  'lateral-shift': 'Lateral shift',
  'axial-shift': 'Axial shift',
};

function digits(step) {
  return Math.max(0, Math.min(3, Math.ceil(-Math.log10(step))));
}

/** The model's turn direction (Controls::turn_sign): the sign of the first non-zero of bending,
 * lateral force and lateral shift; 0 when all are zero. */
export function turnSign(controls) {
  const first = TURNING.map((n) => controls[n]).find((v) => Number.isFinite(v) && v !== 0);
  return first === undefined ? 0 : Math.sign(first);
}

export class ControlPanel {
  /**
   * @param {object} rows the controls' parameter-table rows (name, unit, min, max, step, doc, ...)
   * @param {object} on onChange(controls) with signed values
   */
  constructor(rows, on) {
    this.rows = rows;
    this.on = on;
    this.inputs = {};
    this.outputs = {};
    this.against = {}; // the turning sliders' "against the turn" boxes
    const box = document.getElementById('sliders');
    for (const row of rows) {
      const id = `ctl-${row.name}`;
      const turning = TURNING.includes(row.name);
      const min = turning ? 0 : row.min;
      const max = row.max_exclusive ? row.max - row.step : row.max;
      const wrap = document.createElement('div');
      wrap.className = 'slider';
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = `${LABELS[row.name] ?? row.name} (${row.symbol}, ${row.unit})`;
      const out = document.createElement('output');
      out.htmlFor = id;
      out.id = `${id}-value`;
      const input = document.createElement('input');
      Object.assign(input, { type: 'range', id, min: String(min), max: String(max), step: String(row.step) });
      input.setAttribute('aria-describedby', `${id}-doc`);
      const doc = document.createElement('p');
      doc.className = 'doc';
      doc.id = `${id}-doc`;
      doc.textContent = turning ? `${row.doc}; toward the turn set above, or against it` : row.doc;
      input.addEventListener('input', () => {
        this.show(row.name);
        this.on.onChange(this.values());
      });
      wrap.append(label, out, input);
      if (turning) {
        // A native checkbox inside its label: Tab reaches it, Space toggles it, and its name
        // says which control it belongs to.
        const check = document.createElement('input');
        Object.assign(check, { type: 'checkbox', id: `${id}-against` });
        check.addEventListener('change', () => {
          this.show(row.name);
          this.on.onChange(this.values());
        });
        const toggle = document.createElement('label');
        toggle.className = 'against';
        const who = document.createElement('span');
        who.className = 'visually-hidden';
        who.textContent = `${LABELS[row.name]} `;
        toggle.append(check, who, 'against the turn');
        wrap.append(toggle);
        this.against[row.name] = check;
      }
      wrap.append(doc);
      box.append(wrap);
      this.inputs[row.name] = input;
      this.outputs[row.name] = out;
    }
    for (const id of ['turn-left', 'turn-right']) {
      document.getElementById(id).addEventListener('change', () => {
        for (const name of TURNING) this.show(name);
        this.on.onChange(this.values());
      });
    }
  }

  right() {
    return document.getElementById('turn-right').checked;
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
    if (turn !== 0) document.getElementById(turn < 0 ? 'turn-right' : 'turn-left').checked = true;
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

  show(name) {
    const row = this.rows.find((r) => r.name === name);
    const input = this.inputs[name];
    const v = Number(input.value);
    const d = digits(row.step);
    let text = `${v.toFixed(d)} ${row.unit}`;
    if (TURNING.includes(name) && v !== 0) {
      text += this.sign(name) < 0 ? ' right' : ' left';
      if (this.against[name].checked) text += ' (against the turn)';
    }
    this.outputs[name].textContent = text;
    input.setAttribute('aria-valuetext', text);
  }
}

/** Keyboard shortcuts that leave native keyboard use of buttons and fields alone. */
export function bindShortcuts(actions) {
  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = e.target?.tagName;
    const typing = tag === 'INPUT' && !['range', 'checkbox', 'radio'].includes(e.target.type);
    if (typing || tag === 'TEXTAREA' || tag === 'SELECT') return;
    const native = tag === 'BUTTON' || (tag === 'INPUT' && e.target.type !== 'range') || tag === 'SUMMARY';
    if (e.key === ' ' && !native) {
      e.preventDefault();
      actions.toggle();
    } else if (e.key === 's' || e.key === 'S') {
      e.preventDefault();
      actions.step();
    } else if (e.key === 'r' || e.key === 'R') {
      e.preventDefault();
      actions.reset();
    }
  });
}
