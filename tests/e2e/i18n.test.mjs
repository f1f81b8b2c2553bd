// The string tables, with no browser (www/js/i18n): every shipped locale has every key of the
// English table and no other, each translation keeps the English message's placeholders and
// markup, no key is unused, and the lookup words numbers, plurals and choices the locale's way.
//   node --test tests/e2e/i18n.test.mjs        (the same check for a translator, with the list
//   node tests/e2e/i18n-check.mjs xx           of what is missing: docs/TRANSLATING.md)

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { check, compare, table, unused, WWW } from './i18n-check.mjs';

const load = (file) => import(pathToFileURL(path.join(WWW, file)).href);
const { LOCALES, SOURCE } = await load('js/i18n/locales.js');
const { I18n, negotiate, chooseLocale } = await load('js/i18n/i18n.js');
const { parse, shape } = await load('js/i18n/messages.js');
const { rangeWords, errorWords } = await load('js/controls/labels.js');

const en = await table(SOURCE);
const words = async (code) => new I18n(code, await table(code), en);

test('I1. every shipped locale is complete: no key missing or extra, every placeholder and tag of the English message kept, and every key used by the page', async () => {
  assert.deepEqual(LOCALES.map((l) => l.code), ['en', 'es', 'de', 'fr', 'zh-CN']);
  const { ok, lines } = await check(LOCALES.map((l) => l.code).filter((c) => c !== SOURCE));
  assert.ok(ok, lines.join('\n'));
  console.log(`i18n: ${lines.join('; ')}`);
});

test('I2. the check finds what is wrong: a missing key, an extra one, a lost placeholder, a lost tag, a broken message, an unused key', () => {
  const bad = { ...en };
  delete bad['time.play'];
  bad['time.playy'] = 'Abspielen';
  bad['state.turning'] = 'Gleichmäßige Kurve';
  bad['help.space'] = 'Leertaste: abspielen';
  bad['seq.view'] = 'Folgt {applied';
  const { missing, extra, mismatched } = compare(bad, en);
  assert.deepEqual(missing.map(([k]) => k), ['time.play']);
  assert.deepEqual(extra, ['time.playy']);
  assert.deepEqual(mismatched.map(([k]) => k).sort(), ['help.space', 'seq.view', 'state.turning']);
  assert.deepEqual(unused({ ...en, 'nobody.uses.this': 'x' }), ['nobody.uses.this']);
});

test('I3. numbers the locale\'s way: 9,86 in German, French and Spanish, 9.86 in English and Chinese; a true minus; no sign on zero', async () => {
  const got = {};
  for (const l of LOCALES) got[l.code] = (await words(l.code)).qty(9.8612, 2, 'cm/s');
  assert.deepEqual(got, { en: '9.86 cm/s', es: '9,86 cm/s', de: '9,86 cm/s', fr: '9,86 cm/s', 'zh-CN': '9.86 cm/s' });
  const de = await words('de');
  assert.equal(de.num(-0.25, 2), '\u22120,25');
  assert.equal(de.num(-0.001, 2), '0,00');
  assert.equal(de.num(0.2, 2, { sign: true }), '+0,20');
  assert.equal(de.num(NaN, 2), '–');
  assert.equal(de.num(12345, 0), '12.345');
  assert.equal((await words('fr')).num(1.5, 2, { trim: true }), '1,5');
});

test('I4. plurals and choices by the locale\'s rules, placeholders by name, markup as elements', async () => {
  const de = await words('de');
  assert.equal(de.t('state.settling', { strides: 1, needed: 1 }), 'Einschwingen: 1 von 1 Schritt');
  assert.equal(de.t('state.settling', { strides: 3, needed: 12 }), 'Einschwingen: 3 von 12 Schritten');
  assert.equal(de.t('fall.backedOff', { part: 2, seconds: '40 s' }), 'Die Kurve ist auf die Hälfte dessen reduziert, was stürzte: das ging in einem Probelauf von 40 s gut.');
  assert.ok(de.t('fall.backedOff', { part: 4, seconds: '40 s' }).startsWith('Die Kurve ist auf 1/4 dessen'));
  const zh = await words('zh-CN');
  assert.equal(zh.t('state.settling', { strides: 3, needed: 12 }), '稳定中：3 / 12 步');
  const enW = await words('en');
  assert.equal(enW.t('control.value', { value: '0.40 cm', side: 'right', against: 'yes' }), '0.40 cm right (against the turn)');
  assert.equal(enW.t('state.settling', { strides: 1, needed: 1 }), 'Settling: 1 of 1 stride');
  assert.deepEqual(shape(en['help.space']), { names: [], tags: ['/kbd', 'kbd'] });
  assert.deepEqual(parse('<kbd>S</kbd> {n}').map((n) => n.type), ['tag', 'text', 'tag', 'text', 'arg']);
  assert.throws(() => parse('{n, plural, one {#}}'), /no "other" option/);
  assert.throws(() => parse('a } b'), /unmatched/);
});

test('I5. ranges and the model\'s refusals in the locale\'s words, the parameter and its value kept', async () => {
  const de = await words('de');
  assert.equal(rangeWords(de, { min: -1, max: 1, unit: 'cm', minExclusive: true, maxExclusive: true }), 'von \u22121 bis 1 cm, ohne \u22121 und 1');
  assert.equal(errorWords(de, 'invalid bending = 3: valid range is [-2, 2] rad'), 'bending = 3 ist ungültig: der gültige Bereich ist von \u22122 bis 2 rad');
  assert.equal(errorWords(await words('en'), "invalid bending = 'abc': valid range is a number in [-2, 2] rad"), "invalid bending = 'abc': valid range is a number from \u22122 to 2 rad");
  assert.equal(errorWords(await words('zh-CN'), 'invalid propulsion = 5000: valid range is [10, 2000] dyn'), 'propulsion = 5000 无效：有效范围为从 10 到 2000 dyn');
  assert.match(errorWords(de, 'something else went wrong'), /^das Modell meldet: something else went wrong$/);
});

test('I6. the locale from the link, then the browser\'s languages, then English', () => {
  assert.equal(negotiate(['de-AT']), 'de');
  assert.equal(negotiate(['zh-TW']), 'zh-CN');
  assert.equal(negotiate(['zh-Hans-SG']), 'zh-CN');
  assert.equal(negotiate(['ja', 'fr-CA']), 'fr');
  assert.equal(negotiate(['ja']), null);
  assert.deepEqual(chooseLocale('?locale=es', ['de']), { code: 'es', given: 'es' });
  assert.deepEqual(chooseLocale('', ['pt-BR', 'fr']), { code: 'fr', given: null });
  assert.deepEqual(chooseLocale('?locale=xx', ['ja']), { code: 'en', given: null, error: 'xx' });
});
