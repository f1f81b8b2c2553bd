// The string tables' check, for a translator and for the build (i18n.test.mjs runs it on every
// shipped locale):
//
//   node tests/e2e/i18n-check.mjs            every shipped locale (www/js/i18n/locales.js)
//   node tests/e2e/i18n-check.mjs xx [yy]    these tables (www/js/i18n/locales/xx.js), shipped or not
//
// It lists, for each table, the keys English has and it lacks (with the English message, to
// translate), the keys it has and English does not, and each message whose placeholders or
// markup are not those of the English one, or that does not parse; and, once, the keys of the
// English table no code uses. It exits with 1 if anything is listed. Needs only Node (no build).

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const WWW = path.resolve(HERE, '../../www');
const I18N = path.join(WWW, 'js/i18n');

const load = async (file) => import(pathToFileURL(file).href);
const { parse, shape } = await load(path.join(I18N, 'messages.js'));
const { LOCALES, SOURCE } = await load(path.join(I18N, 'locales.js'));

/** A locale's table (its file's default export); null when there is no file. */
export async function table(code) {
  const file = path.join(I18N, 'locales', `${code}.js`);
  if (!fs.existsSync(file)) return null;
  return (await load(file)).default;
}

const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);

/** What is wrong with the table `messages` against the English `source`: {missing: [[key,
 * english]], extra: [key], mismatched: [[key, why]]}. */
export function compare(messages, source) {
  const missing = Object.keys(source).filter((k) => !(k in messages)).map((k) => [k, source[k]]);
  const extra = Object.keys(messages).filter((k) => !(k in source));
  const mismatched = [];
  for (const [key, message] of Object.entries(messages)) {
    if (!(key in source)) continue;
    if (typeof message !== 'string') {
      mismatched.push([key, `not a text but ${typeof message}`]);
      continue;
    }
    let want;
    let got;
    try {
      want = shape(source[key]);
    } catch (e) {
      mismatched.push([key, `the English message does not parse: ${e.message}`]);
      continue;
    }
    try {
      got = shape(message);
    } catch (e) {
      mismatched.push([key, `does not parse: ${e.message}`]);
      continue;
    }
    if (!same(want.names, got.names)) mismatched.push([key, `placeholders {${got.names.join('}, {')}}, English has {${want.names.join('}, {')}}`]);
    if (!same(want.tags, got.tags)) mismatched.push([key, `markup <${got.tags.join('>, <')}>, English has <${want.tags.join('>, <')}>`]);
  }
  return { missing, extra, mismatched };
}

/** The page's source files whose words are keys: every .js and .html under www/ but the
 * tables themselves. */
function sources(dir = WWW, out = []) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) {
      if (p !== path.join(I18N, 'locales') && e.name !== 'node_modules') sources(p, out);
    } else if (/\.(m?js|html)$/.test(e.name)) {
      out.push(p);
    }
  }
  return out;
}

const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/**
 * The English keys no code uses. A key is used when the code has it as a string ('key',
 * "key", data-i18n="key", data-i18n-attr="attr:key"), or when a template literal with a
 * placeholder can make it (`fall.${reason}.why` uses every fall.*.why).
 */
export function unused(source) {
  const text = sources().map((f) => fs.readFileSync(f, 'utf8')).join('\n');
  const literal = new Set();
  for (const m of text.matchAll(/['"]([A-Za-z][\w.+:-]*)['"]/g)) literal.add(m[1]);
  for (const m of text.matchAll(/data-i18n-attr="([^"]*)"/g)) {
    for (const pair of m[1].split(';')) literal.add(pair.split(':').slice(1).join(':').trim());
  }
  const patterns = [];
  for (const m of text.matchAll(/`([A-Za-z][\w.+:-]*(?:\$\{[^}`]*\}[\w.+:-]*)+)`/g)) {
    const parts = m[1].split(/\$\{[^}]*\}/);
    if (!parts[0].includes('.')) continue; // a key's family is named before its placeholder
    patterns.push(new RegExp(`^${parts.map(escape).join('[^]+')}$`));
  }
  return Object.keys(source).filter((k) => !literal.has(k) && !patterns.some((p) => p.test(k)));
}

/** The check's report as lines, and whether all is well. */
export async function check(codes, { unusedKeys = true } = {}) {
  const source = await table(SOURCE);
  const lines = [];
  let ok = true;
  for (const [key, message] of Object.entries(source)) {
    try {
      parse(message);
    } catch (e) {
      ok = false;
      lines.push(`${SOURCE}: ${key}: ${e.message}`);
    }
  }
  for (const code of codes) {
    const messages = await table(code);
    if (!messages) {
      ok = false;
      lines.push(`${code}: no table www/js/i18n/locales/${code}.js (copy en.js there and translate it)`);
      continue;
    }
    if (!LOCALES.some((l) => l.code === code)) lines.push(`${code}: not in the language menu yet (www/js/i18n/locales.js)`);
    const { missing, extra, mismatched } = compare(messages, source);
    if (!missing.length && !extra.length && !mismatched.length) {
      lines.push(`${code}: complete, ${Object.keys(messages).length} messages`);
      continue;
    }
    ok = false;
    lines.push(`${code}: ${missing.length} missing, ${extra.length} not in English, ${mismatched.length} to fix`);
    for (const [k, en] of missing) lines.push(`  missing  ${k}: ${JSON.stringify(en)}`);
    for (const k of extra) lines.push(`  extra    ${k} (English has no such key)`);
    for (const [k, why] of mismatched) lines.push(`  fix      ${k}: ${why}`);
  }
  if (unusedKeys) {
    const keys = unused(source);
    if (keys.length) {
      ok = false;
      lines.push(`${SOURCE}: ${keys.length} keys no code uses: ${keys.join(', ')}`);
    }
  }
  return { ok, lines };
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const given = process.argv.slice(2);
  const codes = given.length ? given : LOCALES.map((l) => l.code).filter((c) => c !== SOURCE);
  const { ok, lines } = await check(codes);
  console.log(lines.join('\n'));
  process.exit(ok ? 0 : 1);
}
