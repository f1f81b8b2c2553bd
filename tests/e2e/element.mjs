// End-to-end tests of the <quadturn-sim> element on dist/embed-example.html, a companion page
// with two elements beside its text under a strict CSP: both draw and move, sharing one wasm
// download; attribute changes take effect (exactly, never snapped or clamped); values that are
// not valid are reported on the view, the console and as an event, never thrown; removing an
// element frees its simulation and stops its loop; and a host page without 'wasm-unsafe-eval'
// gets the element's own message instead of an uncaught error.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import {
  TEST_TIMEOUT, ARTIFACTS, LAPTOP, browser, base, origin, loadPage, withPage, sleep, waitFor, cspViolations,
} from './harness.mjs';

const PAGE = 'embed-example.html';
const PHONE = { width: 390, height: 844 };

/** Open the companion page and wait for every element's model to run. */
async function openCompanion(options = {}) {
  const p = await loadPage('', { path: PAGE, waitReady: false, ...options });
  const warnings = [];
  p.page.on('console', (m) => {
    // Chromium's hint about the tests' own pixel readbacks (state() below) is not the page's.
    if (m.type() === 'warning' && !m.text().startsWith('Canvas2D: Multiple readback')) warnings.push(m.text());
  });
  try {
    await waitFor(() => p.page.evaluate(() => customElements.get('quadturn-sim') !== undefined
      && [...document.querySelectorAll('quadturn-sim')].every((e) => e.simulation !== null && e.readout !== null)), 30_000, { label: 'both elements to run' });
  } catch (e) {
    await p.close();
    throw new Error(`${e.message}\n${p.errors.join('\n')}`);
  }
  return { ...p, warnings };
}

/** What an element shows and runs now (`sel` a CSS selector of the element). */
const state = (page, sel) => page.$eval(sel, (el) => {
  const s = el.simulation;
  const root = el.shadowRoot;
  const shown = (x) => x && x.getClientRects().length > 0;
  const canvas = root.querySelector('#view');
  const ctx = canvas.getContext('2d');
  const d = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
  const colours = new Set();
  for (let i = 0; i < d.length; i += 16) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
  const notice = root.querySelector('#notice');
  return {
    time: s ? s.time() : null,
    target: s ? s.readout().target : null,
    playing: el.playing,
    colours: colours.size,
    canvas: canvas.getBoundingClientRect().toJSON(),
    box: el.getBoundingClientRect().toJSON(),
    sliders: [...root.querySelectorAll('.slider')].filter(shown).map((x) => x.dataset.control),
    sliderBox: shown(root.querySelector('.slider:not([hidden])')) ? root.querySelector('.slider:not([hidden])').getBoundingClientRect().toJSON() : null,
    measures: [...root.querySelectorAll('.pa-measures .m')].filter(shown).map((m) => m.querySelector('output').id),
    notice: notice.hidden ? null : root.querySelector('#url-message').textContent,
    speed: root.querySelector('#speed').value,
    background: getComputedStyle(root.querySelector('.play-area')).getPropertyValue('--bg').trim(),
    overflows: root.querySelector('.play-area').scrollWidth > root.querySelector('.play-area').clientWidth + 1,
  };
});

const setAttr = (page, sel, name, value) => page.$eval(sel, (el, [n, v]) => (v === null ? el.removeAttribute(n) : el.setAttribute(n, v)), [name, value]);

test('E1. the companion page: two elements beside the text draw and move, with one wasm download, no error, no CSP violation; stacked on a phone', { timeout: TEST_TIMEOUT }, async () => {
  for (const vp of [LAPTOP, PHONE]) {
    const p = await openCompanion({ viewport: vp });
    const { page } = p;
    try {
      const where = `${vp.width}x${vp.height}`;
      const a0 = { slow: await state(page, '#slow'), medium: await state(page, '#medium') };
      await waitFor(async () => (await state(page, '#slow')).time > a0.slow.time + 1 && (await state(page, '#medium')).time > a0.medium.time + 1, 15_000, { label: 'both models to run on' });
      const x = await page.evaluate(() => [...document.querySelectorAll('quadturn-sim')].map((el) => el.readout.t));
      assert.ok(x.every((t) => t > 0), `${where}: both read out: ${x}`);
      for (const id of ['slow', 'medium']) {
        const s = await state(page, `#${id}`);
        assert.ok(s.colours > 6, `${where} #${id}: the view is drawn (${s.colours} colours)`);
        assert.ok(s.canvas.height >= 200, `${where} #${id}: the view is ${s.canvas.height} px high`);
        assert.ok(!s.overflows, `${where} #${id}: nothing wider than the element`);
        assert.deepEqual(s.measures, ['out-speed', 'out-curvature', 'out-radius']);
        assert.equal(s.notice, null, `${where} #${id}: no message`);
      }
      assert.deepEqual((await state(page, '#slow')).sliders, ['propulsion', 'bending'], 'the chosen sliders, and only those');
      assert.deepEqual((await state(page, '#medium')).sliders, ['propulsion', 'lateral-force']);
      assert.deepEqual((await state(page, '#slow')).target, { propulsion: 100, bending: 0.4, 'lateral-force': 0, 'lateral-shift': 0, 'axial-shift': 1 }, 'the attributes are the start');
      // Both move: the walked paths have length.
      const walked = await page.evaluate(() => [...document.querySelectorAll('quadturn-sim')].map((el) => el.simulation.footfalls(0).length));
      assert.ok(walked.every((n) => n > 4), `both walk: ${walked} footfalls`);
      // One module for both.
      const wasm = p.requests.filter((u) => u.endsWith('/quadturn_bg.wasm'));
      assert.equal(wasm.length, 1, `one download of the wasm: ${wasm}`);
      const layout = await page.evaluate(() => {
        const r = (s) => document.querySelector(s).getBoundingClientRect();
        return { text: r('.text'), slow: r('#slow'), medium: r('#medium'), scrollWidth: document.documentElement.scrollWidth, innerWidth };
      });
      assert.ok(layout.scrollWidth <= layout.innerWidth, `${where}: no sideways scroll`);
      if (vp === LAPTOP) {
        assert.ok(layout.text.right <= layout.slow.left && layout.text.right <= layout.medium.left, `the text beside the elements: ${JSON.stringify(layout)}`);
        assert.ok(layout.medium.top >= layout.slow.bottom, 'one above the other');
        const s = await state(page, '#slow');
        assert.ok(s.sliderBox.left >= s.canvas.right, 'sliders beside the view');
      } else {
        assert.ok(layout.slow.top >= layout.text.bottom, 'stacked under the text on a phone');
        const s = await state(page, '#slow');
        assert.ok(s.sliderBox.top >= s.canvas.bottom, 'sliders under the view on a phone');
      }
      await page.screenshot({ path: path.join(ARTIFACTS, `embed-example-${where}.png`), fullPage: true });
      assert.deepEqual(p.errors, [], `${where}: console errors, failed requests`);
      assert.deepEqual(p.warnings, [], `${where}: console warnings`);
      assert.deepEqual(await cspViolations(page), [], `${where}: CSP violations`);
      assert.deepEqual(p.offsite, []);
    } finally {
      await p.close();
    }
  }
});

test('E2. attributes change the model, exactly: controls, a removed one back to the start, the sliders and measures shown, speed, paused, projector', { timeout: TEST_TIMEOUT }, async () => {
  const p = await openCompanion();
  const { page } = p;
  try {
    await setAttr(page, '#slow', 'bending', '0.15');
    // Off the slider's 0.05 steps and not shown as a slider: taken as given, not snapped.
    await setAttr(page, '#slow', 'lateral-force', '37');
    let s = await state(page, '#slow');
    assert.equal(s.target.bending, 0.15);
    assert.equal(s.target['lateral-force'], 37);
    assert.equal(await page.$eval('#slow', (el) => el.shadowRoot.querySelector('#ctl-bending').value), '0.15', 'the slider follows');
    // Each of the five control attributes moves the model's target, the shifts too.
    await setAttr(page, '#slow', 'lateral-shift', '0.1');
    await setAttr(page, '#slow', 'axial-shift', '0.7');
    s = await state(page, '#slow');
    assert.deepEqual([s.target['lateral-shift'], s.target['axial-shift']], [0.1, 0.7]);
    await setAttr(page, '#slow', 'axial-shift', '1');
    await setAttr(page, '#slow', 'lateral-shift', null);
    s = await state(page, '#slow');
    assert.deepEqual([s.target['lateral-shift'], s.target['axial-shift']], [0, 1], 'back, the removed one to its start value');
    await setAttr(page, '#slow', 'lateral-force', null);
    assert.equal((await state(page, '#slow')).target['lateral-force'], 0, 'a removed attribute is the start value again');
    await setAttr(page, '#slow', 'bending', '-0.3');
    assert.equal((await state(page, '#slow')).target.bending, -0.3, 'negative turns right');
    assert.equal(await page.$eval('#slow', (el) => el.shadowRoot.querySelector('#turn-right').checked), true);
    // The model follows its target at a bounded rate (turning only after its straight start).
    await setAttr(page, '#slow', 'propulsion', '150');
    await waitFor(() => page.$eval('#slow', (el) => el.simulation.readout().applied.propulsion === 150), 10_000, { label: 'the model to apply the new propulsion' });

    await setAttr(page, '#slow', 'controls', 'propulsion');
    assert.deepEqual((await state(page, '#slow')).sliders, ['propulsion']);
    await setAttr(page, '#slow', 'controls', '');
    s = await state(page, '#slow');
    assert.deepEqual(s.sliders, [], 'none');
    assert.ok(s.canvas.width > 0.9 * s.box.width, 'the view takes the width without sliders');
    await setAttr(page, '#slow', 'controls', null);
    assert.deepEqual((await state(page, '#slow')).sliders, ['propulsion', 'bending', 'lateral-force', 'lateral-shift', 'axial-shift'], 'all five when absent');

    await setAttr(page, '#slow', 'measures', 'speed,radius');
    assert.deepEqual((await state(page, '#slow')).measures, ['out-speed', 'out-radius']);
    await setAttr(page, '#slow', 'speed', '4');
    assert.equal((await state(page, '#slow')).speed, '4');

    await setAttr(page, '#medium', 'paused', '');
    const t0 = (await state(page, '#medium')).time;
    await sleep(600);
    s = await state(page, '#medium');
    assert.equal(s.playing, false);
    assert.equal(s.time, t0, 'paused: no time passes');
    await setAttr(page, '#medium', 'paused', null);
    await waitFor(async () => (await state(page, '#medium')).time > t0 + 0.2, 10_000, { label: 'to play again' });

    assert.equal((await state(page, '#medium')).background, '#fafaf7');
    await setAttr(page, '#medium', 'projector', '');
    assert.equal((await state(page, '#medium')).background, '#000000', 'the projector palette');
    assert.deepEqual(p.warnings, [], 'no warning for valid values');
    assert.deepEqual(p.errors, []);
  } finally {
    await p.close();
  }
});

test('E3. values that are not valid are named on the view, the console and in an event, with the valid range; never clamped, never thrown', { timeout: TEST_TIMEOUT }, async () => {
  const p = await openCompanion();
  const { page } = p;
  try {
    await page.evaluate(() => {
      window.__invalid = [];
      document.addEventListener('quadturn-invalid', (e) => window.__invalid.push({ id: e.target.id, ...e.detail }));
    });
    const cases = [
      ['bending', '3', 'invalid bending = 3: valid range is [-2, 2] rad'],
      ['bending', 'abc', "invalid bending = 'abc': valid range is a number in [-2, 2] rad"],
      ['propulsion', '', "invalid propulsion = '': valid range is a number in [10, 2000] dyn"],
      ['lateral-shift', '1', 'invalid lateral-shift = 1: valid range is (-1, 1) cm'],
      ['controls', 'bending,wings', "invalid controls = 'bending,wings': valid range is a comma list of propulsion, bending, lateral-force, lateral-shift, axial-shift"],
      ['measures', 'speed,pace', "invalid measures = 'speed,pace': valid range is a comma list of speed, curvature, radius"],
      ['speed', '3', "invalid speed = '3': valid range is one of 0.1, 0.25, 0.5, 1, 2, 4"],
    ];
    // The view words the ranges ("from −2 to 2 rad"); the console and the event keep the model's message.
    const inWords = (m) => page.evaluate(async (m) => (await import('./js/controls/labels.js')).errorWords(await (await import('./js/i18n/i18n.js')).loadI18n('en'), m), m);
    for (const [name, value, message] of cases) {
      await setAttr(page, '#slow', name, value);
      const s = await state(page, '#slow');
      assert.ok(s.notice?.includes(await inWords(message)), `the view names it: ${s.notice}`);
      await waitFor(() => p.warnings.some((w) => w.includes(message)), 5000, { label: `a console warning: ${message}` });
      assert.deepEqual(s.target, { propulsion: 100, bending: 0.4, 'lateral-force': 0, 'lateral-shift': 0, 'axial-shift': 1 }, `${name} = ${value}: nothing changed`);
    }
    const events = await page.evaluate(() => window.__invalid);
    assert.deepEqual(events.map((e) => [e.id, e.attribute, e.value]), cases.map(([n, v]) => ['slow', n, v]), 'an event for each, with the attribute and the value as given');
    assert.deepEqual(events.map((e) => e.message), cases.map((c) => c[2]));
    const s = await state(page, '#slow');
    assert.deepEqual(s.sliders, ['propulsion', 'bending'], 'the sliders as they were');
    assert.equal(s.speed, '1', 'the speed as it was');
    // Valid values again: each message goes with its value.
    for (const [name, value] of [['bending', '0.2'], ['propulsion', '120'], ['lateral-shift', '0'], ['controls', 'bending'], ['measures', null]]) await setAttr(page, '#slow', name, value);
    assert.match((await state(page, '#slow')).notice, /^Not used: invalid speed = '3'/, 'the one still not valid');
    await setAttr(page, '#slow', 'speed', '2');
    assert.equal((await state(page, '#slow')).notice, null, 'all valid: no message');

    // Not valid from the start: the start value instead, and the message.
    const start = await page.evaluate(async () => {
      const el = document.createElement('quadturn-sim');
      el.id = 'late';
      el.setAttribute('propulsion', '5000');
      el.setAttribute('bending', '0.3');
      document.querySelector('main').append(el);
      await el.ready;
      return { target: el.simulation.readout().target, notice: el.shadowRoot.querySelector('#url-message').textContent };
    });
    assert.equal(start.target.propulsion, 330, 'the start value');
    assert.equal(start.target.bending, 0.3);
    assert.match(start.notice, /invalid propulsion = 5000: valid range is from 10 to 2000 dyn/);
    const uncaught = p.errors.filter((e) => e.startsWith('pageerror'));
    assert.deepEqual(uncaught, [], 'nothing thrown');
  } finally {
    await p.close();
  }
});

test('E4. removing an element frees its simulation and stops its loop; the other runs on; a move does not free; put back, it starts anew', { timeout: TEST_TIMEOUT }, async () => {
  const p = await openCompanion();
  const { page } = p;
  try {
    const moved = await page.evaluate(async () => {
      const el = document.querySelector('#medium');
      const sim = el.simulation;
      document.querySelector('main').append(el); // a move: disconnected and connected at once
      await new Promise((r) => setTimeout(r, 50));
      return { same: el.simulation === sim, alive: sim.__wbg_ptr !== 0 };
    });
    assert.deepEqual(moved, { same: true, alive: true }, 'a move keeps the simulation');
    const removed = await page.evaluate(async () => {
      const el = document.querySelector('#slow');
      const sim = el.simulation;
      let frames = 0;
      const count = () => { frames++; };
      el.addEventListener('quadturn-readout', count);
      el.remove();
      await new Promise((r) => setTimeout(r, 400));
      let threw = false;
      try {
        sim.time();
      } catch {
        threw = true;
      }
      return { ptr: sim.__wbg_ptr, simulation: el.simulation, readouts: frames, threw, playing: el.playing, children: el.shadowRoot.querySelector('[role="group"]').childElementCount };
    });
    assert.equal(removed.ptr, 0, 'the wasm object is freed');
    assert.equal(removed.threw, true, 'the freed simulation cannot be used');
    assert.equal(removed.simulation, null);
    assert.equal(removed.readouts, 0, 'no readouts after removal: its timers stopped');
    assert.equal(removed.playing, false, 'its loop stopped');
    assert.equal(removed.children, 0, 'its play area is gone');
    const t0 = (await state(page, '#medium')).time;
    await waitFor(async () => (await state(page, '#medium')).time > t0 + 0.5, 10_000, { label: 'the other element to run on' });
    // Many elements come and go: each one's simulation is freed.
    const many = await page.evaluate(async () => {
      const sims = [];
      for (let k = 0; k < 6; k++) {
        const el = document.createElement('quadturn-sim');
        el.setAttribute('controls', '');
        document.body.append(el);
        await el.ready;
        sims.push(el.simulation);
        el.remove();
      }
      await new Promise((r) => setTimeout(r, 50));
      // And one put back after removal starts anew.
      const el = document.createElement('quadturn-sim');
      document.body.append(el);
      await el.ready;
      const first = el.simulation;
      el.remove();
      await new Promise((r) => setTimeout(r, 50));
      document.body.append(el);
      await el.ready;
      const t = el.simulation.time();
      return { freed: sims.every((s) => s.__wbg_ptr === 0), firstFreed: first.__wbg_ptr === 0, renewed: el.simulation !== first && t < 1 };
    });
    assert.deepEqual(many, { freed: true, firstFreed: true, renewed: true });
    assert.deepEqual(p.errors, []);
  } finally {
    await p.close();
  }
});

test('E5. a host page whose CSP lacks \'wasm-unsafe-eval\' gets the element\'s message, not an uncaught error', { timeout: TEST_TIMEOUT }, async () => {
  const context = await browser.newContext({ viewport: LAPTOP });
  try {
    const html = `<!doctype html><html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self'; style-src 'self'">
<title>No wasm</title><script type="module" src="quadturn-sim.js"></script></head>
<body><quadturn-sim propulsion="200"></quadturn-sim></body></html>`;
    // The later route is tried first: the host page, then anything else from the test server.
    await context.route('**/*', (route) => (route.request().url().startsWith(origin + '/') ? route.continue() : route.abort()));
    await context.route(`${base}csp-host.html`, (route) => route.fulfill({ status: 200, contentType: 'text/html', body: html }));
    const page = await context.newPage();
    const uncaught = [];
    page.on('pageerror', (e) => uncaught.push(String(e)));
    await page.goto(`${base}csp-host.html`);
    const message = await waitFor(() => page.evaluate(() => {
      const el = document.querySelector('quadturn-sim');
      const m = el.shadowRoot?.querySelector('.qt-message');
      return m && !m.hidden && /could not start/.test(m.textContent) ? m.textContent : null;
    }), 15_000, { label: 'the element to say the model could not start' });
    assert.match(message, /The model could not start: .*(WebAssembly|wasm|Content Security)/i);
    assert.deepEqual(uncaught, [], 'nothing uncaught');
    const rejected = await page.evaluate(() => document.querySelector('quadturn-sim').ready.then(() => false, () => true));
    assert.equal(rejected, true, 'ready rejects');
  } finally {
    await context.close();
  }
});
