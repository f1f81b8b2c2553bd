// The page's words in the class's language: one string table per locale (locales/CODE.js, keyed
// by message, English the source), looked up by key with named placeholders and plural forms
// (messages.js), and numbers written the locale's way by Intl.NumberFormat (9,86 in German).
// Which locale: the link's ?locale=, then the browser's languages, then English; an element's
// own `locale` attribute, then its page's lang (quadturn-sim.js).
//
// The page, an embed and each <quadturn-sim> element each hold an I18n; nothing here is global
// but the loaded tables, shared by all.

import { tokens } from './messages.js';
import { LOCALES, SOURCE } from './locales.js';

const MINUS = '\u2212';

const tables = new Map(); // code -> Promise of its messages

/** A locale's string table (its module's default export), loaded once. */
function table(code) {
  if (!tables.has(code)) tables.set(code, import(`./locales/${code}.js`).then((m) => m.default));
  return tables.get(code);
}

export class I18n {
  /**
   * @param {string} code a shipped locale (LOCALES)
   * @param {object} messages its table; @param {object} source the English table, for what
   *   the locale lacks (a shipped locale lacks nothing: tests/e2e/i18n.test.mjs)
   */
  constructor(code, messages, source) {
    this.locale = code;
    this.dir = LOCALES.find((l) => l.code === code)?.dir ?? 'ltr';
    this.messages = messages;
    this.source = source;
    this.rules = new Intl.PluralRules(code);
    this.formats = new Map();
    this.missing = new Set();
    this.fmt = { number: (x) => this.num(x, 3, { trim: true }), plural: (n) => this.rules.select(n) };
  }

  has(key) {
    return key in this.messages || key in this.source;
  }

  message(key) {
    const m = this.messages[key] ?? this.source[key];
    if (m === undefined && !this.missing.has(key)) {
      this.missing.add(key);
      console.error(`quadturn: no message "${key}" in the string tables`);
    }
    return m;
  }

  /** The message `key` as plain text, with `args` (text or numbers) in its placeholders; the
   * key itself, if no table has it. */
  t(key, args = {}) {
    const m = this.message(key);
    if (m === undefined) return key;
    return tokens(m, args, this.fmt).map((p) => p.text ?? '').join('');
  }

  /** Put the message `key` into `el`, its markup (<code>, <kbd>, ...) as elements. */
  render(el, key, args = {}) {
    const m = this.message(key);
    if (m === undefined) {
      el.textContent = key;
      return;
    }
    const stack = [document.createDocumentFragment()];
    for (const p of tokens(m, args, this.fmt)) {
      const top = stack[stack.length - 1];
      if (p.text !== undefined) top.append(p.text);
      else if (!p.close) stack.push(top.appendChild(document.createElement(p.tag)));
      else if (stack.length > 1) stack.pop();
    }
    el.replaceChildren(stack[0]);
  }

  #format(digits, trim, sign) {
    const id = `${digits}/${trim}/${sign}`;
    let f = this.formats.get(id);
    if (!f) {
      f = new Intl.NumberFormat(this.locale, {
        minimumFractionDigits: trim ? 0 : digits,
        maximumFractionDigits: digits,
        signDisplay: sign ? 'exceptZero' : 'negative',
        useGrouping: 'min2',
      });
      this.formats.set(id, f);
    }
    return f;
  }

  /**
   * A number the locale's way with `digits` decimals ("9,86"), a true minus sign, no sign on a
   * zero; '–' for none (null, NaN). o.trim: at most `digits` decimals, trailing zeros dropped;
   * o.sign: a + on positive numbers too.
   */
  num(x, digits = 0, { trim = false, sign = false } = {}) {
    if (x === null || x === undefined || !Number.isFinite(x)) return '–';
    return this.#format(digits, trim, sign).format(x).replace(/-/g, MINUS);
  }

  /** A quantity: the number and its unit, kept on one line ("9,86 cm/s"); '–' for none. */
  qty(x, digits, unit, o = {}) {
    const n = this.num(x, digits, o);
    return n === '–' || !unit ? n : `${n} ${unit}`;
  }

  /** A share (0.45) as the locale writes a percentage ("45 %" in German). */
  pct(share, digits = 0) {
    if (!Number.isFinite(share)) return '–';
    return new Intl.NumberFormat(this.locale, { style: 'percent', maximumFractionDigits: digits }).format(share);
  }

  /** Items joined the locale's way: "a, b and c" (or "a, b or c"). */
  list(items, type = 'conjunction') {
    return new Intl.ListFormat(this.locale, { type }).format(items);
  }
}

/** The table for `code` (a shipped locale) with the English one behind it. */
export async function loadI18n(code) {
  const [messages, source] = await Promise.all([table(code), table(SOURCE)]);
  return new I18n(code, messages, source);
}

const language = (tag) => {
  try {
    const l = new Intl.Locale(tag).maximize();
    return { language: l.language, script: l.script };
  } catch {
    return null;
  }
};

/**
 * The shipped locale that serves the wanted language tags best, in their order: the same tag,
 * then the same language in the same script (de-AT: de; zh-SG: zh-CN), then the same language
 * at all (zh-TW: zh-CN); null when none is shipped.
 */
export function negotiate(wanted) {
  const tags = wanted.filter((t) => typeof t === 'string' && t);
  const shipped = LOCALES.map((l) => ({ code: l.code, ...language(l.code) }));
  for (const tag of tags) {
    const exact = shipped.find((l) => l.code.toLowerCase() === tag.toLowerCase());
    if (exact) return exact.code;
    const w = language(tag);
    const same = w && shipped.find((l) => l.language === w.language && l.script === w.script);
    if (same) return same.code;
  }
  for (const tag of tags) {
    const w = language(tag);
    const near = w && shipped.find((l) => l.language === w.language);
    if (near) return near.code;
  }
  return null;
}

/**
 * The page's locale: the link's `locale` (`given` is its text), then the browser's languages,
 * then English. `error`: the link's value when no shipped locale serves it.
 */
export function chooseLocale(search, languages) {
  const q = new URLSearchParams(search);
  const browser = () => negotiate([...languages]) ?? SOURCE;
  if (!q.has('locale')) return { code: browser(), given: null };
  const given = q.get('locale');
  const code = negotiate([given.trim()]);
  return code ? { code, given } : { code: browser(), given: null, error: given };
}

/** Words for the static markup under `root`: data-i18n="key" fills an element with its
 * message, data-i18n-attr="aria-label:key; title:key2" sets attributes. */
export function localize(root, i18n) {
  for (const el of root.querySelectorAll('[data-i18n]')) i18n.render(el, el.dataset.i18n);
  for (const el of root.querySelectorAll('[data-i18n-attr]')) {
    for (const pair of el.dataset.i18nAttr.split(';')) {
      const [attr, key] = pair.split(':').map((s) => s.trim());
      if (attr && key) el.setAttribute(attr, i18n.t(key));
    }
  }
}

let page = null;

/**
 * The page's I18n (its embed's too), made once: the locale chosen, <html lang dir> set, the
 * title and the static markup worded. `linkError` is the link's locale when it served none.
 */
export function pageI18n() {
  page ??= (async () => {
    const choice = chooseLocale(location.search, navigator.languages ?? [navigator.language]);
    const i18n = await loadI18n(choice.code);
    i18n.given = choice.given;
    i18n.linkError = choice.error ?? null;
    document.documentElement.lang = i18n.locale;
    document.documentElement.dir = i18n.dir;
    localize(document, i18n);
    return i18n;
  })();
  return page;
}
