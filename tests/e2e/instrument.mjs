// End-to-end tests of the page as an honest instrument in a class (issue 22): the live readout
// calls only the figures' steady turns turns; a fall leaves no measure and is told once, beside
// the animal; the heatmaps compare at a glance; the Tour shows its claims side by side from the
// settled gait; a class's tablets cannot swipe the page away; Step is visible; the words; and
// the smaller points (no chattering live regions, a ghost in sight, the goal status, a small
// element, "Turn less" that walks). Each drives the animation clock where it measures simulated
// time (harness.mjs loadPage({clock: true})).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import {
  TEST_TIMEOUT, DIST, base, loadPage, withPage, text, readNumber, value, sleep, waitFor, setSlider, goScreen, fastForward, mode,
} from './harness.mjs';

/** Is the element's box wholly inside the window? */
const inView = (page, selector) => page.$eval(selector, (el) => {
  const r = el.getBoundingClientRect();
  return el.getClientRects().length > 0 && r.width > 0 && r.top >= -0.5 && r.left >= -0.5 && r.bottom <= innerHeight + 0.5 && r.right <= innerWidth + 0.5;
});

const rect = (page, selector) => page.$eval(selector, (el) => el.getBoundingClientRect().toJSON());
const overlap = (a, b) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;

/** Canvas pixels of the animal (its paws' and COM's exact colours, PALETTE.normal) inside a
 * client rectangle, and in all of the view. */
const animalPixels = (page, box) => page.$eval('#view', (c, box) => {
  const want = new Set(['d35400', '16a085', '8e44ad', '2c6fbb', 'c0392b'].map((h) => parseInt(h, 16)));
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const r = c.getBoundingClientRect();
  const dpr = c.width / c.clientWidth;
  let inside = 0;
  let all = 0;
  for (let y = 0; y < c.height; y++) {
    for (let x = 0; x < c.width; x++) {
      const i = 4 * (y * c.width + x);
      if (d[i + 3] !== 255 || !want.has((d[i] << 16) | (d[i + 1] << 8) | d[i + 2])) continue;
      all++;
      const cx = r.left + x / dpr;
      const cy = r.top + y / dpr;
      if (cx >= box.left && cx <= box.right && cy >= box.top && cy <= box.bottom) inside++;
    }
  }
  return { inside, all };
}, box);

// ---------------------------------------------------------------- 1. the live readout

test('I1. the live readout applies the figures\' rule: a spin on the spot is never a turn; a preset turns steadily at once; a moved slider settles first; the state chip tells the states apart', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&propulsion=100&lateral-force=500', async ({ page }) => {
    // The spin the page once read as a 1.23 /cm record turn (from 25 s on): 50 s, never a turn.
    const seen = new Set();
    for (let k = 0; k < 10; k++) {
      await fastForward(page, 5, { chunk: 5 });
      const state = await text(page, 'out-state');
      seen.add(state.replace(/\d+ of (\d+)/, 'n of $1'));
      assert.doesNotMatch(state, /^Turning/, `t = ${await text(page, 'out-time')}: ${state}`);
      assert.equal(await text(page, 'out-curvature'), '–', `t = ${await text(page, 'out-time')}: no curvature for a gait that is no steady turn`);
    }
    assert.equal(await text(page, 'out-state'), 'Spinning on the spot');
    assert.equal(await text(page, 'out-radius'), 'spinning');
    assert.equal(await page.getAttribute('.pa-state', 'data-state'), 'not_steady');
    assert.ok(seen.has('Starting: walking straight, then turning in') && seen.has('Settling: n of 12 strides'), `states seen: ${[...seen].join(' | ')}`);

    // A preset starts from its settled gait: a steady turn within 2 s, with its radius.
    await page.selectOption('#preset', 'bending-slow');
    await fastForward(page, 2);
    const chip = await text(page, 'out-state');
    const m = /^Turning steadily, radius ([\d.]+) cm left$/.exec(chip);
    assert.ok(m, chip);
    const k = await readNumber(page, 'out-curvature');
    // The curvature is shown to 0.001 /cm and the radius to 0.1 cm: they agree within both roundings.
    assert.ok(Math.abs(1 / k - Number(m[1])) <= 0.05 + 0.0005 / (k * k), `curvature ${k} /cm and radius ${m[1]} cm`);
    assert.equal(await text(page, 'out-radius'), `${m[1]} cm left`);
    assert.equal(await page.getAttribute('.pa-state', 'data-state'), 'turning');
    assert.match(await text(page, 'preset-description'), /Started from the settled gait/);

    // A slider moved: settling, nothing judged, then the new turn.
    await setSlider(page, 'ctl-bending', 0.3);
    await fastForward(page, 2);
    assert.match(await text(page, 'out-state'), /^Settling: \d+ of 12 strides$/);
    assert.equal(await text(page, 'out-curvature'), '–');
    assert.equal(await text(page, 'out-radius'), 'settling');
    await fastForward(page, 24, { chunk: 6 });
    const again = /^Turning steadily, radius ([\d.]+) cm left$/.exec(await text(page, 'out-state'));
    assert.ok(again && Number(again[1]) > Number(m[1]), `a wider turn with less bend: ${await text(page, 'out-state')}`);

    // Straight walking says so.
    await page.selectOption('#preset', 'straight');
    await fastForward(page, 1);
    assert.equal(await text(page, 'out-state'), 'Walking straight');
    assert.equal(await text(page, 'out-radius'), 'straight');
    assert.equal(await text(page, 'out-curvature'), '0.000 /cm');
    console.log(`readout: spin states ${[...seen].join(' | ')}; bending-slow ${chip}; 0.3 rad ${again[0]}`);
  }, { clock: true });
});

// ---------------------------------------------------------------- 2. a fall

test('I2. after a fall no measure is shown, the reason is told once, beside the animal and not over it', { timeout: TEST_TIMEOUT }, async () => {
  for (const follow of [true, false]) {
    await withPage('?speed=4&propulsion=330&bending=1.5', async ({ page }) => {
      if (!follow) {
        await page.click('#view-toggle');
        await page.uncheck('#follow');
        await page.click('#view-toggle');
      }
      for (let k = 0; k < 15 && !(await page.isVisible('#failure')); k++) await fastForward(page, 2);
      await fastForward(page, 0.3);
      assert.equal(await page.isVisible('#failure'), true, 'the model fell');
      for (const id of ['out-speed', 'out-curvature', 'out-radius', 'out-stride', 'out-duty-lf']) assert.equal(await text(page, id), '–', `#${id}`);
      assert.equal(await text(page, 'out-state'), 'Fell');
      const box = await rect(page, '#failure');
      const px = await animalPixels(page, box);
      assert.ok(px.all > 20, `the animal is drawn: ${JSON.stringify(px)}`);
      assert.equal(px.inside, 0, `follow ${follow}: none of the animal under the fall's box ${JSON.stringify(box)}: ${JSON.stringify(px)}`);
    }, { clock: true });
  }
});

// ---------------------------------------------------------------- 3. the figures

/** The plot area of the heatmap in client px. */
const plotBox = (page) => page.$eval('#fig-heatmap', (c) => {
  const r = c.getBoundingClientRect();
  const [x, y, w, h] = c.dataset.plot.split(' ').map(Number);
  return { x: r.left + c.clientLeft + x, y: r.top + c.clientTop + y, w, h };
});

async function computePanel(page, kind, n = 10, axialShift = 1) {
  await page.selectOption('#fig-kind', kind);
  await page.selectOption('#fig-resolution', String(n));
  await page.fill('#fig-axial-shift', String(axialShift));
  await page.click('#fig-run');
  await waitFor(async () => /^done/.test(await text(page, 'fig-status')), 60_000, { label: `the ${kind} panel` });
}

/** The colour of a cell's pixel at (fx, fy) of its box (0.5, 0.5 the centre). */
const cellColour = (page, col, row, n, fx = 0.5, fy = 0.5) => page.$eval('#fig-heatmap', (el, [col, row, n, fx, fy]) => {
  const [x, y, w, h] = el.dataset.plot.split(' ').map(Number);
  const dpr = el.width / el.clientWidth;
  const px = Math.round((x + (col + fx) * (w / n)) * dpr);
  const py = Math.round((y + h - (row + 1 - fy) * (h / n)) * dpr);
  return [...el.getContext('2d').getImageData(px, py, 1, 1).data.slice(0, 3)].map((v) => v.toString(16).padStart(2, '0')).join('');
}, [col, row, n, fx, fy]);

test('I3. the heatmaps compare at a glance: one shared scale from steady turns only, not-steady cells grey with a dot, 5 and 15 cm/s marked at 1024 px, a fallen cell says so before it is watched, a click loads the hovered cell', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page }) => {
    await computePanel(page, 'bending');
    const shared = /0 to 0\.50 \/cm, the scale every panel of this body shares/;
    assert.match(await text(page, 'fig-caption'), shared, 'bending on the shared scale');
    // With a mouse, the cell loaded is the hovered one, even a hair across its edge.
    await page.evaluate(() => document.addEventListener('quadturn-load', (e) => { window.__figLoad = e.detail; }));
    {
      const box = await plotBox(page);
      // A third of a pixel left of the edge between two columns: the left one is hovered.
      const edge = box.x + 4 * (box.w / 10);
      await page.mouse.move(edge - 0.3, box.y + box.h * 0.5);
      const hovered = await text(page, 'fig-hover');
      await page.mouse.down();
      await page.mouse.up();
      const loaded = await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'the click to load' });
      assert.equal(Math.round(loaded.propulsion), Number(/^propulsion (\d+) dyn/.exec(hovered)[1]), `the cell read out (${hovered}) is the one loaded`);
    }
    await computePanel(page, 'lateral-force');
    const caption = await text(page, 'fig-caption');
    assert.match(caption, shared, 'lateral force on the same one, though its steady turns reach less');
    // The paper's bands are marked at this width, with their edges labelled.
    const ticks = (await page.$eval('#fig-heatmap', (c) => c.dataset.ticks)).split(' ');
    assert.ok(ticks.includes('5') && ticks.includes('15'), `x ticks at 1024 px: ${ticks.join(', ')}`);
    // Its own scale on demand: the panel's largest steady turn.
    await page.check('#fig-own-scale');
    assert.match(await text(page, 'fig-caption'), /this panel's own scale, 0 to 0\.2\d \/cm/);
    await page.uncheck('#fig-own-scale');

    // A cell that stood without a steady turn is grey with a dark dot; a fallen one hatched.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#fig-csv')]);
    const lines = fs.readFileSync(await download.path(), 'utf8').trim().split('\n');
    const header = lines[1].split(',');
    const rows = lines.slice(2).map((l) => Object.fromEntries(l.split(',').map((v, i) => [header[i], v])));
    const at = (i) => ({ col: Math.floor(i / 10), row: i % 10 });
    const unsteady = rows.findIndex((r) => r.stable === 'true' && r.steady !== 'true');
    const fell = rows.findIndex((r) => r.stable !== 'true');
    assert.ok(unsteady >= 0 && fell >= 0, 'the panel has both kinds');
    const u = at(unsteady);
    assert.equal(await cellColour(page, u.col, u.row, 10, 0.15, 0.15), 'c8c8cc', 'a not-steady cell is grey');
    assert.equal(await cellColour(page, u.col, u.row, 10), '1d1d1f', 'with a dark dot');
    // Loading the fallen cell says so before anyone watches it.
    const box = await plotBox(page);
    const f = at(fell);
    await page.mouse.click(box.x + (f.col + 0.5) * (box.w / 10), box.y + box.h - (f.row + 0.5) * (box.h / 10));
    await waitFor(async () => /^This cell fell in the protocol at t = [\d.]+ s: the model will fall\. Loaded into the model/.test(await text(page, 'fig-loaded')), 5000, { label: 'the fallen cell\'s warning' });
    assert.equal(await text(page, 'fig-watch'), 'Watch it fall');
    await page.mouse.click(box.x + (u.col + 0.5) * (box.w / 10), box.y + box.h - (u.row + 0.5) * (box.h / 10));
    await waitFor(async () => /^This cell stood but made no steady turn/.test(await text(page, 'fig-loaded')), 5000, { label: 'the not-steady cell\'s warning' });
    assert.match(await text(page, 'fig-hover'), /mean curvature [\d.]+ 1\/cm · stood, but no steady turn/);
    assert.doesNotMatch(await text(page, 'fig-hover'), /radius|left turn/, 'no radius, no turn for it');
  }, { viewport: { width: 1024, height: 768 } });
});

test('I3b. on a tablet a tap leaves the map where it was, and the cell loaded is the one read out', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page }) => {
    await computePanel(page, 'bending');
    await page.evaluate(() => document.addEventListener('quadturn-load', (e) => { window.__figLoad = e.detail; }));
    const before = await rect(page, '#fig-heatmap');
    const box = await plotBox(page);
    const p = { x: box.x + box.w * 0.55, y: box.y + box.h * 0.35 };
    await page.touchscreen.tap(p.x, p.y);
    await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'the first tap to load' });
    await sleep(300);
    const after = await rect(page, '#fig-heatmap');
    assert.deepEqual([after.top, after.left, after.height], [before.top, before.left, before.height], 'the map did not move');
    const [page_, window_] = await page.evaluate(() => [document.documentElement.scrollHeight, innerHeight]);
    assert.ok(page_ <= window_, `and the tablet's page still fits: ${page_} px in ${window_}`);
    const first = await page.evaluate(() => window.__figLoad);
    await page.evaluate(() => { window.__figLoad = null; });
    await page.touchscreen.tap(p.x, p.y);
    const second = await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'the second tap to load' });
    assert.deepEqual(second, first, 'a second tap on the same spot is the same cell');
    assert.match(await text(page, 'fig-hover'), new RegExp(`^propulsion ${Math.round(first.propulsion)} dyn`));
  }, { viewport: { width: 820, height: 1180 }, touch: true });
});

// ---------------------------------------------------------------- 4. the Tour

test('I4. the Tour shows: each regime from its settled gait with its rival beside it, the claim measured within 2 s, both sets of measures, the words following the sliders, Previous and Next in place, a prediction to make', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('#tour', async ({ page }) => {
    const steps = Number(/of (\d+)$/.exec(await text(page, 'tour-count'))[1]);
    assert.equal(steps, 6);
    const places = [];
    const said = [];
    for (let i = 0; i < steps; i++) {
      places.push(JSON.stringify([await rect(page, '#tour-prev'), await rect(page, '#tour-next')].map((r) => [Math.round(r.left), Math.round(r.top)])));
      const title = await text(page, 'tour-title');
      if (i < steps - 1) {
        await page.click('#tour-show');
        await fastForward(page, 2);
        const result = await text(page, 'tour-result');
        said.push(`${title}: ${result}`);
        if (i === 0) {
          assert.match(result, /^Measured: walking straight, curvature 0\.000 \/cm\.$/);
          assert.equal(await page.isVisible('#tour-ghost-radius'), false, 'no ghost for the straight walk');
        } else {
          const m = /^Measured: the model turns ([\d.]+) times as sharply as the ghost \(their radii below\)\.$/.exec(result);
          assert.ok(m && Number(m[1]) > 1.05, `${title}: ${result}`);
          // Both sets of measures, and the model's are the view's; their ratio the one said.
          const radius = async (id) => Number(/^([\d.]+) cm left$/.exec(await text(page, id))?.[1]);
          const [mine, its] = [await radius('tour-model-radius'), await radius('tour-ghost-radius')];
          assert.ok(Math.abs(its / mine / Number(m[1]) - 1) < 0.05, `${title}: radii ${mine} and ${its} cm, "${result}"`);
          assert.equal(await text(page, 'out-radius'), await text(page, 'tour-model-radius'));
          assert.match(await text(page, 'ghost-status'), /^running: t = /);
          assert.ok((await readNumber(page, 'out-time')) > 5, 'from the settled gait, not from a standstill');
          assert.notEqual(await page.$eval('#view', (c) => c.dataset.ghost), '', 'the ghost is drawn');
        }
        if (/shift where the paws land/.test(title)) {
          // The words follow the slider's sign.
          assert.match(await text(page, 'tour-watch'), /for a left turn/);
          assert.doesNotMatch(await text(page, 'tour-watch'), /to the right, so/);
          assert.match(await text(page, 'ctl-lateral-shift-value'), /cm left$/);
        }
      } else {
        // The last step: predict, then Play.
        assert.match(title, /predict/i);
        assert.equal(await page.isVisible('#tour-predict'), true);
        assert.equal(await text(page, 'tour-show'), 'Set it up');
        await page.click('#tour-show');
        await fastForward(page, 0.2);
        assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false', 'it waits, paused');
        assert.ok((await readNumber(page, 'out-time')) < 0.1, 'at its start');
        await page.check('#tour-answer-fall');
        await page.click('#play');
        for (let k = 0; k < 20 && !/^It /.test(await text(page, 'tour-result')); k++) await fastForward(page, 2);
        const result = await text(page, 'tour-result');
        said.push(`${title}: ${result}`);
        assert.match(result, /^It (tipped over after [\d.]+ s|turned steadily|walked on)[^]* You predicted "tip over": (right|the model did otherwise)\.$/);
      }
      if (i < steps - 1) await page.click('#tour-next');
    }
    assert.equal(new Set(places).size, 1, `Previous and Next stay in place: ${places.join(' ')}`);
    console.log(`tour:\n  ${said.join('\n  ')}`);
  }, { clock: true, viewport: { width: 1366, height: 768 } });
});

test('I4b. each Tour step that states a claim shows the verdict docs/claims/claims.json has for its statements; in English the CLI\'s words on demand, in German the line only; without the file, no line and the Tour works', { timeout: TEST_TIMEOUT }, async () => {
  const file = JSON.parse(fs.readFileSync(path.join(DIST, 'data/claims.json'), 'utf8'));
  const { STEPS } = await import(pathToFileURL(path.join(DIST, 'js/tour/steps.js')).href);
  const words = {
    en: { holds: 'holds', partly: 'holds in part', fails: 'does not hold' },
    de: { holds: 'trifft zu', partly: 'trifft zum Teil zu', fails: 'trifft nicht zu' },
  };
  const line = { en: (v) => `Full sweep (quadturn claims): ${words.en[v]}.`, de: (v) => `Der volle Sweep des Modells (quadturn claims): ${words.de[v]}.` };
  const said = [];
  for (const locale of ['en', 'de']) {
    await withPage(`?locale=${locale}#tour`, async ({ page }) => {
      await waitFor(() => page.isVisible('#tour-sweep'), 5000, { label: 'the full sweep\'s line', page });
      for (const [i, s] of STEPS.entries()) {
        if (!s.claims) {
          assert.equal(await page.isVisible('#tour-sweep'), false, `step ${s.id} states no claim: no line`);
        } else {
          const statements = s.claims.map((id) => file.claims.find((c) => c.id === id));
          const want = ['fails', 'partly', 'holds'].find((v) => statements.some((c) => c.verdict === v));
          assert.equal(await text(page, 'tour-sweep-line'), line[locale](want), `step ${s.id} (${s.claims.join(', ')})`);
          assert.ok(await inView(page, '#tour-sweep-line'), `step ${s.id}: the line in the window`);
          assert.equal(await page.isVisible('#tour-sweep-about'), locale === 'en', 'the CLI\'s English words on demand in English only');
          if (locale === 'en') {
            await page.click('#tour-sweep-about');
            assert.equal(await page.isVisible('#tour-sweep-info'), true, 'the info button opens the detail');
            const detail = await text(page, 'tour-sweep-info');
            for (const c of statements) {
              for (const part of [c.id, c.paper, c.rule, c.measured]) assert.ok(detail.includes(part), `step ${s.id}: "${part}" in the detail: ${detail}`);
            }
            await page.keyboard.press('Escape');
            assert.equal(await page.isVisible('#tour-sweep-info'), false, 'Escape closes it');
          } else {
            assert.equal(await page.$eval('#tour-sweep-statements', (e) => e.textContent), '', 'no English detail in a German page');
          }
          said.push(`${locale} ${s.id}: ${await text(page, 'tour-sweep-line')}`);
        }
        if (i < STEPS.length - 1) await page.click('#tour-next');
      }
    });
  }
  // The line follows the file, whatever it holds (here the first step's statement fails); and
  // without the file the Tour is as before, with no line and no error of its own.
  const { page, close, errors } = await loadPage('#tour');
  try {
    const first = STEPS[0].claims[0];
    const edited = { ...file, claims: file.claims.map((c) => (c.id === first ? { ...c, verdict: 'fails' } : c)) };
    await page.route('**/data/claims.json', (route) => route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(edited) }));
    await page.reload();
    await waitFor(async () => (await page.isVisible('#tour-sweep')) && (await text(page, 'tour-sweep-line')) === line.en('fails'), 20_000, { label: `${first}: "does not hold", as the file now says`, page });
    await page.unroute('**/data/claims.json');
    await page.route('**/data/claims.json', (route) => route.fulfill({ status: 404, body: 'not here' }));
    await page.reload();
    await waitFor(() => page.evaluate(() => document.body?.dataset.ready === '1'), 20_000, { label: 'the page again', page });
    await sleep(500);
    assert.equal(await page.isVisible('#tour-sweep'), false, 'no line without the file');
    await page.click('#tour-next');
    assert.match(await text(page, 'tour-title'), /\S/);
    assert.equal(await page.isVisible('#tour-sweep'), false, 'no line without the file');
    assert.ok(errors.some((e) => /claims\.json/.test(e)), `the file was missing: ${errors.join('; ')}`);
    const own = errors.filter((e) => !/claims\.json/.test(e));
    assert.deepEqual(own, [], 'no error but the missing file\'s own');
  } finally {
    await close();
  }
  console.log(`tour verdicts:\n  ${said.join('\n  ')}`);
});

// ---------------------------------------------------------------- 5. a class's devices

/** A one-finger swipe through CDP's touch events, in small moves like a hand. */
async function swipe(cdp, from, to, steps = 14) {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  for (let i = 1; i <= steps; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps }] });
    await sleep(12);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await sleep(500);
}

test('I5. on a tablet a sideways swipe anywhere does not navigate the page away (no swipe-back), and overscroll is off', { timeout: TEST_TIMEOUT }, async () => {
  const p = await loadPage('', { viewport: { width: 820, height: 1180 }, touch: true, waitReady: false, path: '../../embed-host.html' });
  try {
    const { page, context } = p;
    // A page to go back to, then the instrument.
    await page.goto(`${base}index.html#steer`);
    await page.waitForFunction(() => document.body.dataset.ready === '1');
    const here = page.url();
    const cdp = await context.newCDPSession(page);
    assert.equal(await page.evaluate(() => getComputedStyle(document.documentElement).overscrollBehaviorX), 'none');
    // Swipes of the 350-410 px from the edges, on the header, the view, the panel and
    // the measures: none but a slider's row.
    for (const [spot, dx] of [['h1', 350], ['#view', 410], ['#steer-heading', -380], ['.pa-measures', 390]]) {
      const r = await rect(page, spot);
      const y = r.top + Math.min(r.height / 2, 20);
      const x0 = dx > 0 ? 8 : 812;
      await swipe(cdp, { x: x0, y }, { x: x0 + dx, y: y + 4 });
      assert.equal(page.url(), here, `a swipe of ${dx} px on ${spot} left the page for ${page.url()}`);
    }
    assert.equal(await page.evaluate(() => document.body.dataset.ready), '1', 'the page is still the page');
  } finally {
    await p.close();
  }
});

test('I5b. a Goal that cannot start says so on the view, where it was tapped', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&propulsion=330&bending=1.5#steer', async ({ page }) => {
    for (let k = 0; k < 15 && !(await page.isVisible('#failure')); k++) await fastForward(page, 2);
    await page.click('#goal-tool');
    const v = await rect(page, '#view');
    await page.mouse.click(v.left + v.width * 0.7, v.top + v.height * 0.3);
    await fastForward(page, 0.2);
    assert.equal(await page.isVisible('#notice'), true, 'a message on the view');
    assert.match(await text(page, 'url-message'), /^No goal: the model has fallen: reset it before giving it a goal\.$/);
    assert.ok(await inView(page, '#notice'));
    const [n, f] = [await rect(page, '#notice'), await rect(page, '#failure')];
    assert.ok(!overlap(n, f), 'the message and the fall one above the other');
  }, { clock: true, viewport: { width: 1024, height: 768 } });
});

// ---------------------------------------------------------------- 6. Step

test('I6. Step is visible: a press (or S) is one frame of 1/60 s, Shift a stride', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=1&paused=1', async ({ page }) => {
    await page.click('#play');
    await fastForward(page, 8);
    await page.click('#play');
    await fastForward(page, 0.2);
    const x0 = Number((await text(page, 'out-position')).split(',')[0]);
    const t0 = await readNumber(page, 'out-time');
    await page.evaluate(() => document.activeElement?.blur());
    for (let k = 0; k < 10; k++) await page.keyboard.press('s');
    await sleep(250);
    const t1 = await readNumber(page, 'out-time');
    const x1 = Number((await text(page, 'out-position')).split(',')[0]);
    assert.ok(Math.abs(t1 - t0 - 10 / 60) <= 0.006, `10 presses: ${t1 - t0} s`);
    assert.ok(x1 - x0 > 1, `and the body moved ${x1 - x0} cm (once 0.2 cm)`);
    // Shift: to the next touchdown of the left forelimb; the next one a whole stride.
    await page.keyboard.press('Shift+S');
    await sleep(200);
    const t2 = await readNumber(page, 'out-time');
    await page.click('#step', { modifiers: ['Shift'] });
    await sleep(250);
    const t3 = await readNumber(page, 'out-time');
    const f = await readNumber(page, 'out-stride');
    assert.ok(Math.abs((t3 - t2) - 1 / f) < 0.02 + 0.05 / f, `a stride: ${t3 - t2} s against 1 / ${f} Hz`);
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false', 'still paused');
    console.log(`step: 10 frames ${(t1 - t0).toFixed(3)} s, ${(x1 - x0).toFixed(2)} cm; a stride ${(t3 - t2).toFixed(3)} s at ${f} Hz`);
  }, { clock: true });
});

// ---------------------------------------------------------------- 7. words

test('I7. words: one Speed, plain labels, one naming of the paws, h and D defined, ranges in words, no empty path error for a point goal', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&lateral-shift=1', async ({ page }) => {
    const labels = await page.$$eval('#play-area label', (ls) => ls.filter((l) => l.getClientRects().length || l.closest('#more')).map((l) => l.textContent.trim()));
    // One speed of the animal (the time controls' own is "Sim speed").
    assert.deepEqual(labels.filter((l) => /^Speed\b|\(propulsion\)/.test(l)).sort(), ['Leg force (propulsion)', 'Speed'], `labels: ${labels.join(' | ')}`);
    assert.ok(labels.some((l) => /^Leg force \(propulsion\)$/.test(l)) && labels.some((l) => /^Land further back \(axial shift\)$/.test(l)), labels.join(' | '));
    assert.ok(!labels.some((l) => /Quicker steps/.test(l)));
    assert.deepEqual(await page.$$eval('#more label', (ls) => ls.slice(0, 2).map((l) => l.textContent)), ['Start-up', 'Steered by']);
    assert.equal(await text(page, 'out-mode'), 'the sliders');
    // The link's bad shift, its range in words.
    assert.match(await text(page, 'url-message'), /invalid lateral-shift = 1: valid range is from −1 to 1 cm, not including −1 and 1/);
    // A straight start never says it is turning in.
    assert.equal(await text(page, 'out-state'), 'Starting: walking straight first');
    await fastForward(page, 2);
    assert.doesNotMatch(await text(page, 'out-state'), /Turning in/);
    // The paws: LF, RF, LH, RH everywhere, the footfall strip too.
    assert.match(await page.getAttribute('#footfall', 'aria-label'), /RH, LH, RF, LF/);
    assert.doesNotMatch(await page.content(), /\b(HR|HL|FR|FL)\b/);
    // h and D in the details where the model's words use them.
    const info = async (name) => {
      await page.click(`#ctl-${name}-about`);
      const t = await text(page, `ctl-${name}-info`);
      await page.keyboard.press('Escape');
      return t;
    };
    const shift = await info('lateral-shift');
    assert.match(shift, /\|s\| < h/);
    assert.match(shift, /h\s*half the body's width[^;]*; 1 cm for this mouse/);
    assert.match(shift, /as a signed value from −1 to 1 cm, not including −1 and 1/);
    assert.match(await info('axial-shift'), /D\s*the longest a leg reaches in stance[^;]*; 5 cm for this mouse/);
    // A point goal: its end says no path error, and its progress is all of it.
    await goScreen(page, 'steer');
    await page.fill('#steer-ahead', '8');
    await page.fill('#steer-left', '0');
    await page.click('#steer-start');
    for (let k = 0; k < 15 && !/^Goal reached/.test(await text(page, 'steer-announce')); k++) await fastForward(page, 2);
    const end = await text(page, 'steer-announce');
    assert.match(end, /^Goal reached in [\d.]+ s with .+\. The sliders are yours again\.$/);
    assert.doesNotMatch(end, /path error|–/);
    assert.equal(await text(page, 'steer-progress'), 'reached');
  }, { clock: true });
});

// ---------------------------------------------------------------- 8. smaller points

test('I8. no live region chatters: while the model runs a screen reader hears the verdict when it changes, a few seconds apart at most', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4', async ({ page }) => {
    await page.evaluate(() => {
      window.__spoken = [];
      const live = (n) => {
        const el = n.nodeType === 1 ? n : n.parentElement;
        const region = el?.closest('[aria-live], [role="status"], [role="alert"], [role="log"], output');
        if (!region) return null;
        const setting = region.getAttribute('aria-live');
        return setting === 'off' ? null : region;
      };
      new MutationObserver((list) => {
        for (const m of list) {
          const r = live(m.target);
          if (r && !r.closest('[hidden]')) window.__spoken.push([performance.now(), r.id || r.className, r.textContent]);
        }
      }).observe(document.body, { subtree: true, childList: true, characterData: true });
    });
    await page.selectOption('#preset', 'lateral-force-medium');
    await sleep(5000);
    const spoken = await page.evaluate(() => window.__spoken);
    const texts = spoken.map((s) => s.slice(1).join(': '));
    assert.ok(spoken.length <= 3, `${spoken.length} live changes in 5 s: ${texts.join(' | ')}`);
    for (let i = 1; i < spoken.length; i++) {
      if (spoken[i][1] === 'announce-state' && spoken[i - 1][1] === 'announce-state') assert.ok(spoken[i][0] - spoken[i - 1][0] >= 3900, 'state changes at most every 4 s');
    }
    assert.ok(texts.some((t) => /^announce-state: Turning steadily, radius [\d.]+ cm left$/.test(t)), `the verdict is said: ${texts.join(' | ')}`);
    for (const id of ['out-time', 'out-speed', 'out-curvature', 'out-radius', 'out-state']) assert.equal(await page.getAttribute(`#${id}`, 'aria-live'), 'off', `#${id} is no live region`);
  });
});

test('I8b. with Follow on the ghost stays in view; during a goal at 1024x768 projector the status does not overlap, and the tablet\'s Steer screen does not grow', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4#steer', async ({ page }) => {
    await fastForward(page, 4);
    await page.click('#st-ghost');
    await page.click('#ghost-start');
    await page.fill('#ghost-lateral-force', '200');
    await page.click('#ghost-apply');
    await fastForward(page, 30, { chunk: 6 });
    const [gx, gy] = (await page.$eval('#view', (c) => c.dataset.ghost)).split(' ').map(Number);
    const v = await page.$eval('#view', (c) => [c.clientWidth, c.clientHeight]);
    assert.ok(gx > 0 && gy > 0 && gx < v[0] && gy < v[1], `the ghost at (${gx}, ${gy}) in a ${v[0]} x ${v[1]} view after 30 s`);
  }, { clock: true });
  await withPage('?speed=4&projector=1#steer', async ({ page }) => {
    await page.selectOption('#steer-course', 'circle');
    await page.click('#steer-start');
    await fastForward(page, 6);
    const boxes = await page.$$eval('#steer-status > div', (ds) => ds.map((d) => [d.querySelector('label').getBoundingClientRect().toJSON(), d.querySelector('output').getBoundingClientRect().toJSON(), d.querySelector('label').textContent]));
    for (const [l, o, name] of boxes) assert.ok(!overlap(l, o), `"${name}" runs into its value`);
    for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) assert.ok(!overlap(boxes[i][1], boxes[j][0]) && !overlap(boxes[i][0], boxes[j][1]), `${boxes[i][2]} and ${boxes[j][2]}`);
    const r = await page.evaluate(() => [document.documentElement.scrollHeight, innerHeight]);
    assert.ok(r[0] <= r[1], `1024x768 projector, a goal: ${r[0]} px of page in ${r[1]}`);
  }, { clock: true, viewport: { width: 1024, height: 768 } });
  await withPage('?speed=4#steer', async ({ page }) => {
    const before = await page.evaluate(() => document.documentElement.scrollHeight);
    await page.selectOption('#steer-course', 'circle');
    await page.tap('#steer-start');
    await fastForward(page, 6);
    const after = await page.evaluate(() => [document.documentElement.scrollHeight, innerHeight]);
    assert.ok(after[0] <= Math.max(before, after[1]), `the tablet's page grew from ${before} to ${after[0]} px during a goal`);
    assert.ok(after[0] <= after[1], `820x1180, a goal: ${after[0]} px of page in ${after[1]}`);
  }, { clock: true, viewport: { width: 820, height: 1180 }, touch: true });
});

test('I8c. a small <quadturn-sim>: its state on one line, and a notice never over the fall\'s buttons', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('', async ({ page }) => {
    await page.evaluate(() => {
      const el = document.createElement('quadturn-sim');
      el.id = 'small';
      Object.assign(el.style, { width: '520px', height: '340px' }); // CSSOM: the page's CSP allows no style attribute
      el.setAttribute('propulsion', '330');
      el.setAttribute('bending', '1.5');
      el.setAttribute('speed', '4');
      el.setAttribute('controls', 'bending,propulsion');
      document.querySelector('main').prepend(el);
    });
    await waitFor(() => page.$eval('#small', (el) => el.simulation !== null), 15_000, { label: 'the element to run' });
    await page.$eval('#small', (el) => el.setAttribute('measures', 'speed,pace'));
    await waitFor(() => page.$eval('#small', (el) => el.readout?.failure !== null && el.readout?.failure !== undefined), 30_000, { label: 'the small one to fall' });
    await sleep(300);
    const r = await page.$eval('#small', (el) => {
      const root = el.shadowRoot;
      const box = (s) => root.querySelector(s).getBoundingClientRect().toJSON();
      const chip = root.querySelector('#out-state');
      return { view: box('#view'), chip: box('#out-state'), line: parseFloat(getComputedStyle(chip).lineHeight) || 1.3 * parseFloat(getComputedStyle(chip).fontSize), notice: box('#notice'), buttons: [...root.querySelectorAll('#failure button')].map((b) => b.getBoundingClientRect().toJSON()), text: root.querySelector('#failure-text').textContent };
    });
    assert.ok(r.view.width < 300 && r.view.height < 200, `a small view: ${Math.round(r.view.width)} x ${Math.round(r.view.height)}`);
    assert.ok(r.chip.height < 2 * r.line, `the state on one line: ${r.chip.height} px high`);
    for (const b of r.buttons) {
      assert.ok(!overlap(b, r.notice), `a fall button under the notice: ${JSON.stringify(b)} ${JSON.stringify(r.notice)}`);
      assert.ok(b.top >= r.view.top && b.bottom <= r.view.bottom && b.left >= r.view.left && b.right <= r.view.right, `a fall button off the view: ${JSON.stringify(b)} in ${JSON.stringify(r.view)}`);
    }
    assert.match(r.text, /^Fell at t = [\d.]+ s: [^:]+\.$/, 'the reason in a few words');
  }, { path: 'embed-example.html', waitReady: false, viewport: { width: 1024, height: 768 } });
});

test('I8d. "Turn less and reset" leads to a walking model, for falls from each strategy', { timeout: TEST_TIMEOUT }, async () => {
  const falls = ['propulsion=330&bending=1.5', 'propulsion=330&lateral-force=300', 'propulsion=850&lateral-shift=0.8&axial-shift=0.4'];
  const seen = [];
  for (const q of falls) {
    await withPage(`?speed=4&${q}`, async ({ page }) => {
      for (let k = 0; k < 20 && !(await page.isVisible('#failure')); k++) await fastForward(page, 3, { chunk: 3 });
      assert.equal(await page.isVisible('#failure'), true, `${q} falls`);
      await page.click('#recover-backoff');
      const why = await text(page, 'backoff-text');
      await fastForward(page, 40, { chunk: 8 });
      assert.equal(await page.isVisible('#failure'), false, `${q}, turned less (${why}), fell again`);
      seen.push(`${q}: ${why.replace(/: that.*/, '')}`);
    }, { clock: true });
  }
  console.log(`turn less: ${seen.join('; ')}`);
});
