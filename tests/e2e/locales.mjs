// The page in the class's language (js/i18n): German and Chinese at 1024x768 in projector mode
// and on a portrait tablet, each screen fitting the window with none of the English table's
// words left in sight and the measures written the locale's way ("9,86 cm/s"); the locale from
// the link, then the browser's language; the language menu keeping the settings; the embed and
// the <quadturn-sim> element taking `locale` too; a locale the page does not ship reported.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { TEST_TIMEOUT, loadPage, withPage, text, sleep, waitFor, goScreen, fitReport, value } from './harness.mjs';
import { table } from './i18n-check.mjs';

const PROJECTOR = { width: 1024, height: 768 };
const TABLET = { width: 820, height: 1180 };
const SCREENS = ['walk', 'steer', 'figures', 'tour'];

/**
 * The visible texts of the page (each element's own text, its placeholder-free label words,
 * and the buttons' and options' text) that are an English message of the source table which the
 * locale words otherwise: what a class would read in English.
 */
async function englishInSight(page, english, translated) {
  const words = new Set(Object.entries(english).filter(([k, m]) => !/[{<]/.test(m) && translated[k] !== m).map(([, m]) => m.trim()));
  const seen = await page.evaluate(() => {
    const out = [];
    const visible = (el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden';
    for (const el of document.querySelectorAll('body *')) {
      if (!visible(el) || el.closest('[hidden]')) continue;
      const own = [...el.childNodes].filter((n) => n.nodeType === Node.TEXT_NODE).map((n) => n.textContent).join('').trim();
      if (own) out.push(own);
      for (const attr of ['aria-label', 'title']) if (el.getAttribute(attr)) out.push(el.getAttribute(attr).trim());
    }
    for (const o of document.querySelectorAll('select option')) if (o.closest('select').getClientRects().length) out.push(o.textContent.trim());
    out.push(document.title);
    return out;
  });
  return [...new Set(seen.filter((s) => words.has(s)))];
}

for (const code of ['de', 'zh-CN']) {
  test(`L1. ${code}: every screen fits 1024x768 projector and an 820x1180 tablet with no English word of the string table in sight; the measures in the locale's numbers`, { timeout: TEST_TIMEOUT }, async () => {
    const [english, translated] = await Promise.all([table('en'), table(code)]);
    const { page, close, errors } = await loadPage(`?locale=${code}&projector=1&speed=4`, { viewport: PROJECTOR });
    const seen = [];
    try {
      assert.deepEqual(await page.evaluate(() => [document.documentElement.lang, document.documentElement.dir]), [code, 'ltr']);
      assert.equal(await page.$eval('#locale-menu [aria-current]', (b) => b.dataset.locale), code, 'the language menu marks the locale');
      assert.equal(await page.$eval('#locale', (b) => b.textContent), code === 'de' ? 'DE' : '中文', 'the button names it');
      assert.equal(await text(page, 'reset-all'), translated['header.resetAll']);
      for (const vp of [PROJECTOR, TABLET]) {
        await page.setViewportSize(vp);
        for (const screen of SCREENS) {
          await goScreen(page, screen);
          if (screen === 'figures' && vp === PROJECTOR) {
            // A small panel: its caption, cell readout and status in the locale's words.
            await page.selectOption('#fig-resolution', '10');
            await page.click('#fig-run');
            const done = translated['fig.status.done'].split(':')[0].split('：')[0];
            await waitFor(async () => (await text(page, 'fig-status')).startsWith(done), 60_000, { label: `the panel's "${done}"`, page });
            await page.focus('#fig-heatmap');
          }
          await sleep(200);
          const where = `${code} ${vp.width}x${vp.height} #${screen}`;
          const r = await fitReport(page);
          if (vp === PROJECTOR) {
            assert.ok(r.scrollHeight <= r.innerHeight, `${where}: the page scrolls (${r.scrollHeight} > ${r.innerHeight})`);
            if (screen === 'walk') assert.equal(r.slidersInside, 5, `${where}: ${r.slidersInside} of 5 sliders in view`);
          }
          assert.ok(r.scrollWidth <= r.innerWidth, `${where}: the page scrolls sideways (${r.scrollWidth} > ${r.innerWidth})`);
          assert.deepEqual(await englishInSight(page, english, translated), [], `${where}: English in sight`);
          if (screen === 'figures' && vp === PROJECTOR) seen.push(`${where}: ${await text(page, 'fig-caption')} | ${await text(page, 'fig-hover')}`);
          seen.push(`${where}: ${r.scrollWidth}x${r.scrollHeight}`);
        }
      }
      await goScreen(page, 'walk');
      // The speed as the locale writes it: a decimal comma in German, a point in Chinese.
      const decimal = code === 'de' ? ',' : '.';
      const speed = new RegExp(`^\\d+\\${decimal}\\d\\d cm/s$`);
      await waitFor(async () => speed.test(await text(page, 'out-speed')), 10_000, { label: `a speed like 9${decimal}86 cm/s`, page });
      assert.match(await text(page, 'out-time'), new RegExp(`^\\d+\\${decimal}\\d\\d s$`));
      assert.match(await text(page, 'ctl-bending-value'), new RegExp(`^0\\${decimal}00 rad$`));
      seen.push(`${code}: speed ${await text(page, 'out-speed')}, state "${await text(page, 'out-state')}"`);
      assert.deepEqual(errors, [], 'no console errors (no key missing from the tables)');
    } finally {
      await close();
    }
    console.log(`locale:\n  ${seen.join('\n  ')}`);
  });
}

test('L2. the locale: the link\'s, then the browser\'s language (de-AT: de, zh-TW: zh-CN), then English; one the page lacks is reported and the browser\'s used', { timeout: TEST_TIMEOUT }, async () => {
  const lang = (page) => page.evaluate(() => document.documentElement.lang);
  // (i18n.test.mjs checks the matching of more tags; here, that the browser's reach the page.)
  for (const [browserLocale, want] of [['de-AT', 'de'], ['zh-TW', 'zh-CN'], ['ja-JP', 'en']]) {
    await withPage('', async ({ page }) => assert.equal(await lang(page), want, `a browser in ${browserLocale}`), { locale: browserLocale });
  }
  await withPage('?locale=fr', async ({ page }) => {
    assert.equal(await lang(page), 'fr', 'the link before the browser');
    assert.equal(await page.isVisible('#url-message'), false);
  }, { locale: 'de-DE' });
  await withPage('?locale=xx', async ({ page }) => {
    assert.equal(await lang(page), 'de', 'an unknown locale: the browser\'s');
    assert.match(await text(page, 'url-message'), /locale = „xx“: diese Seite spricht en, es, de, fr, zh-CN/);
  }, { locale: 'de-DE' });
});

test('L3. the language menu reopens the page in that language with the settings, and Copy link keeps it', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?propulsion=500&speed=2#steer', async ({ page }) => {
    await page.click('#locale');
    assert.equal(await page.isVisible('#locale-menu'), true, 'the menu opens');
    await Promise.all([page.waitForURL(/locale=zh-CN/), page.click('#locale-menu [data-locale="zh-CN"]')]);
    await waitFor(() => page.evaluate(() => document.body?.dataset.ready === '1'), 20_000, { label: 'the page in Chinese', page });
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'zh-CN');
    assert.equal(await value(page, 'ctl-propulsion'), '500');
    assert.equal(await value(page, 'speed'), '2');
    assert.equal(await page.evaluate(() => document.body.dataset.screen), 'steer');
    assert.equal(await text(page, 'tab-walk'), '行走与转弯');
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.click('#copy-link');
    await waitFor(async () => /locale=zh-CN/.test(page.url()), 5000, { label: 'the link to keep the locale', page });
  });
});

test('L4. the embed and the element take locale: ?embed=1&locale=de, <quadturn-sim locale="fr">, and a change of the attribute rewords it', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?embed=1&controls=bending&locale=de', async ({ page }) => {
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'de');
    assert.equal(await page.$eval('.slider[data-control="bending"] label', (l) => l.firstChild.textContent.trim()), 'Körper biegen');
  });
  const { page, close, errors } = await loadPage('', { path: 'embed-example.html', waitReady: false });
  try {
    const words = () => page.evaluate(() => {
      const el = document.querySelector('quadturn-sim');
      const root = el.shadowRoot;
      return el.readout ? { play: root.querySelector('#play').textContent, lang: root.querySelector('.play-area').lang, speed: root.querySelector('#out-speed').textContent } : null;
    });
    await waitFor(async () => (await words()) !== null, 30_000, { label: 'the element to run', page });
    assert.equal((await words()).play, 'Pause', 'the page\'s lang (en): English');
    await page.evaluate(() => document.querySelector('quadturn-sim').setAttribute('locale', 'fr'));
    await waitFor(async () => (await words())?.lang === 'fr', 20_000, { label: 'the element in French', page });
    await waitFor(async () => /^\d+,\d\d cm\/s$/.test((await words()).speed), 10_000, { label: 'a French speed', page });
    assert.equal((await words()).play, 'Pause');
    await page.evaluate(() => document.querySelector('quadturn-sim').setAttribute('locale', 'zh-CN'));
    await waitFor(async () => (await words())?.play === '暂停', 20_000, { label: 'the element in Chinese', page });
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});
