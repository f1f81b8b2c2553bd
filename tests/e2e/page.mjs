// End-to-end tests of the page as a classroom instrument: each screen fits the window at the
// projector, laptop and desktop sizes; the embed fits a 640 x 400 iframe; touch scrolls and
// only the push tool pushes; a goal hands the sliders back; Reset all; projector mode; the
// CSP as served; the follow and whole-walk views; the simulation speed; the fall's recovery;
// the presets in the regimes they name; and the link's checks that once broke unnoticed
// (a bad speed= dropped silently, paused=0 pausing).
//
// Tests that measure simulated time or need the model far along drive the animation clock
// themselves (harness.mjs loadPage({clock: true})): no assertion here depends on how fast
// the machine is.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  TEST_TIMEOUT, base, origin, loadPage, withPage, text, readNumber, value, sleep, waitFor,
  setSlider, goScreen, copyLink, fastForward, fitReport, cspViolations, mode, STARTED,
} from './harness.mjs';

const DESKTOPS = [
  { width: 1024, height: 768 },
  { width: 1366, height: 768 },
  { width: 1920, height: 1080 },
];
const SCREENS = ['walk', 'steer', 'figures', 'tour'];

const screenOf = (page) => page.evaluate(() => document.body.dataset.screen);

/** Is the element's box wholly inside the window? */
const inView = (page, selector) => page.$eval(selector, (el) => {
  const r = el.getBoundingClientRect();
  return el.getClientRects().length > 0 && r.width > 0 && r.top >= -0.5 && r.left >= -0.5 && r.bottom <= innerHeight + 0.5 && r.right <= innerWidth + 0.5;
});

// ---------------------------------------------------------------- fitting the window

test('P1. each screen fits 1024x768, 1366x768 and 1920x1080 with no page scroll, the play area, sliders, time controls and measures in view', { timeout: TEST_TIMEOUT }, async () => {
  const { page, close } = await loadPage('?speed=4', { viewport: DESKTOPS[0] });
  const seen = [];
  try {
    for (const vp of DESKTOPS) {
      await page.setViewportSize(vp);
      for (const projector of [false, true]) {
        if ((await page.isChecked('#contrast')) !== projector) await page.click('#contrast');
        for (const screen of SCREENS) {
          await goScreen(page, screen);
          await sleep(150);
          const r = await fitReport(page);
          const where = `${vp.width}x${vp.height}${projector ? ' projector' : ''} #${screen}`;
          assert.ok(r.scrollHeight <= r.innerHeight, `${where}: the page scrolls (${r.scrollHeight} > ${r.innerHeight})`);
          assert.ok(r.scrollWidth <= r.innerWidth, `${where}: the page scrolls sideways (${r.scrollWidth} > ${r.innerWidth})`);
          if (screen === 'figures') {
            for (const s of ['#fig-heatmap', '#fig-run', '#fig-kind']) assert.ok(await inView(page, s), `${where}: ${s} in view`);
          } else {
            for (const part of ['canvas', 'time', 'speed', 'curvature', 'radius']) {
              assert.ok(r[part]?.inside, `${where}: the ${part} is not in view: ${JSON.stringify(r[part])}`);
            }
            assert.ok(r.canvas.h >= 0.45 * vp.height, `${where}: the view is ${r.canvas.h} px high`);
            // The measures right under the view.
            assert.ok(r.speed.y - (r.canvas.y + r.canvas.h) < 40, `${where}: the measures are ${r.speed.y - (r.canvas.y + r.canvas.h)} px under the view`);
            for (const id of ['play', 'step', 'reset', 'speed']) assert.ok(await inView(page, `#${id}`), `${where}: #${id} in view`);
          }
          if (screen === 'walk') assert.equal(r.slidersInside, 5, `${where}: ${r.slidersInside} of 5 sliders in view`);
          seen.push(`${where}: ${r.scrollHeight}/${r.innerHeight}${r.canvas ? `, view ${r.canvas.w}x${r.canvas.h}, measures at y ${r.speed.y}` : ''}`);
        }
      }
    }
    // With a goal steering, the lock note and its Stop join the sliders: all still in view.
    await page.setViewportSize(DESKTOPS[0]);
    await goScreen(page, 'steer');
    await page.selectOption('#steer-course', 'circle');
    await page.click('#steer-start');
    await waitFor(async () => (await mode(page)) === 'goal', 5000, { label: 'the goal to start' });
    await goScreen(page, 'walk');
    await waitFor(() => page.isVisible('#manual-stop'), 5000, { label: 'the Stop by the locked sliders' });
    const r = await fitReport(page);
    assert.ok(r.scrollHeight <= r.innerHeight, `1024x768 projector, goal: the page scrolls (${r.scrollHeight})`);
    assert.equal(r.slidersInside, 5, `1024x768 projector, goal: ${r.slidersInside} of 5 sliders in view`);
    assert.ok(await inView(page, '#manual-stop'), 'the Stop is in view');
  } finally {
    await close();
  }
  console.log(`fit:\n  ${seen.join('\n  ')}`);
});

test('P2. at tablet and phone widths the page stacks, with the measures right under the view and nothing wider than the window', { timeout: TEST_TIMEOUT }, async () => {
  for (const vp of [{ width: 820, height: 1180 }, { width: 390, height: 844 }]) {
    await withPage('', async ({ page }) => {
      for (const screen of SCREENS) {
        await goScreen(page, screen);
        const r = await fitReport(page);
        const where = `${vp.width}x${vp.height} #${screen}`;
        assert.ok(r.scrollWidth <= r.innerWidth, `${where}: ${r.scrollWidth} px wide`);
        if (screen === 'figures') continue;
        assert.ok(r.canvas.inside && r.speed.inside && r.curvature.inside, `${where}: the view and its measures in the first screen: ${JSON.stringify(r)}`);
        assert.ok(r.speed.y - (r.canvas.y + r.canvas.h) < 40, `${where}: the measures are ${r.speed.y - (r.canvas.y + r.canvas.h)} px under the view`);
        assert.ok(r.time.y + r.time.h <= r.innerHeight, `${where}: the time controls in the first screen`);
      }
      // The strategy select of the figures, which once made the phone's page 489 px wide.
      await goScreen(page, 'figures');
      const w = await page.$eval('#fig-kind', (s) => s.getBoundingClientRect().right);
      assert.ok(w <= vp.width, `#fig-kind ends at ${w} px`);
    }, { viewport: vp, touch: true });
  }
});

// ---------------------------------------------------------------- the embed

test('P3. embed: ?embed=1&controls=bending,propulsion in a 640x400 iframe on a plain page fits with no scroll', { timeout: TEST_TIMEOUT }, async () => {
  const src = 'sub/path/index.html?embed=1&controls=bending,propulsion&speed=2';
  await withPage(`?src=${encodeURIComponent(src)}`, async ({ page }) => {
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    await waitFor(() => frame.evaluate(() => document.body?.dataset.ready === '1'), 30_000, { label: 'the embedded page to start' });
    const r = await frame.evaluate(() => ({
      scrollHeight: document.documentElement.scrollHeight, innerHeight, scrollWidth: document.documentElement.scrollWidth, innerWidth,
      header: getComputedStyle(document.querySelector('header')).display,
      sliders: [...document.querySelectorAll('.slider')].filter((s) => s.getClientRects().length).map((s) => s.dataset.control),
    }));
    assert.deepEqual([r.innerWidth, r.innerHeight], [640, 400], 'the iframe is 640 x 400');
    assert.ok(r.scrollHeight <= r.innerHeight && r.scrollWidth <= r.innerWidth, `no scroll inside the frame: ${JSON.stringify(r)}`);
    assert.equal(r.header, 'none', 'no header');
    assert.deepEqual(r.sliders, ['propulsion', 'bending'], 'the chosen sliders, and only those');
    for (const s of ['#view', '#play', '#step', '#reset', '#speed', '#out-speed', '#out-curvature', '#out-radius', '#ctl-bending', '#ctl-propulsion', '#turn-left']) {
      assert.ok(await inView(frame, s), `${s} in view in the frame`);
    }
    assert.equal(await value(frame, 'speed'), '2', 'the usual parameters work');
    const t0 = await readNumber(frame, 'out-time');
    await waitFor(async () => (await readNumber(frame, 'out-time')) > t0 + 0.5, 10_000, { label: 'the embedded model to run' });
    await setSlider(frame, 'ctl-bending', 0.2);
    assert.match(await text(frame, 'ctl-bending-value'), /0\.20 rad left/);
  }, { path: '../../embed-host.html', waitReady: false });
  // A control that is not one is named, with the valid names.
  await withPage('?embed=1&controls=bending,wings', async ({ page }) => {
    const msg = await text(page, 'url-message');
    assert.match(msg, /controls = "bending,wings"/);
    assert.match(msg, /"wings" is not a control; valid names are propulsion, bending, lateral-force, lateral-shift, axial-shift/);
  });
});

// ---------------------------------------------------------------- touch

/** A one-finger swipe through CDP's touch events, in small moves like a hand. */
async function swipe(page, cdp, from, to, steps = 12) {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  for (let i = 1; i <= steps; i++) {
    const p = { x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps };
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [p] });
    await sleep(16);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await sleep(400);
}

const centre = (page, selector) => page.$eval(selector, (el) => {
  const r = el.getBoundingClientRect();
  return { x: r.left + r.width / 2, y: r.top + r.height / 2, w: r.width, h: r.height };
});

test('P4. touch at 820x1180: a vertical swipe on the view scrolls and does not push, a tap is no goal, sliders ignore vertical pans; only the push tool pushes; targets are 44 px', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('#steer', async ({ page, context }) => {
    const cdp = await context.newCDPSession(page);
    // Room to scroll, whatever the screen's own height: the test is of the gesture.
    await page.evaluate(() => { document.querySelector('.app').style.paddingBottom = '900px'; });
    const room = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight);
    assert.ok(room > 300, `${room} px to scroll`);
    await waitFor(async () => (await text(page, 'out-stage')) === STARTED, 30_000, { label: 'the start-up to end', page });

    // A swipe up on the view: the page scrolls, the model is not pushed.
    const v = await centre(page, '#view');
    await swipe(page, cdp, { x: v.x, y: v.y + 150 }, { x: v.x + 10, y: v.y - 150 });
    const scrolled = await page.evaluate(() => scrollY);
    assert.ok(scrolled > 100, `a vertical swipe on the view scrolled the page by ${scrolled} px`);
    assert.equal(await text(page, 'push-status'), '', 'and pushed nothing');
    assert.equal(await mode(page), 'manual');
    // A tap on the view: no goal, nothing locked.
    await page.evaluate(() => scrollTo(0, 0));
    await sleep(200);
    const v2 = await centre(page, '#view');
    await page.touchscreen.tap(v2.x + 60, v2.y - 40);
    await sleep(400);
    assert.equal(await mode(page), 'manual', 'a tap on the view starts no goal');
    assert.equal(await page.$eval('#manual-controls', (f) => f.disabled), false, 'the sliders stay free');

    // The push tool, on purpose: now a swipe on the view pushes, and the page stays put.
    await page.click('#st-push');
    await page.tap('#push-tool');
    assert.equal(await page.getAttribute('#push-tool', 'aria-pressed'), 'true');
    await page.evaluate(() => scrollTo(0, 0));
    await sleep(200);
    const v3 = await centre(page, '#view');
    await swipe(page, cdp, { x: v3.x, y: v3.y + 60 }, { x: v3.x, y: v3.y - 60 });
    assert.match(await text(page, 'push-status'), /^Push of \d+ g·cm\/s/, 'with the push tool a drag pushes');
    assert.equal(await page.evaluate(() => scrollY), 0, 'and does not scroll');
    await page.tap('#tool-done');
    assert.equal(await page.getAttribute('#push-tool', 'aria-pressed'), 'false');

    // Sliders: a vertical pan scrolls and leaves them; a sideways drag moves them.
    await goScreen(page, 'walk');
    await page.$eval('#ctl-lateral-force', (el) => el.scrollIntoView({ block: 'center' }));
    await sleep(200);
    const y0 = await page.evaluate(() => scrollY);
    const s = await centre(page, '#ctl-lateral-force');
    await swipe(page, cdp, { x: s.x + s.w * 0.3, y: s.y }, { x: s.x + s.w * 0.3 + 6, y: s.y - 200 });
    assert.equal(Number(await value(page, 'ctl-lateral-force')), 0, 'a vertical pan on a slider leaves it alone');
    assert.ok((await page.evaluate(() => scrollY)) > y0 + 100, 'and scrolls the page');
    const s2 = await centre(page, '#ctl-lateral-force');
    await swipe(page, cdp, { x: s2.x - s2.w * 0.45, y: s2.y }, { x: s2.x, y: s2.y + 3 });
    const f = Number(await value(page, 'ctl-lateral-force'));
    assert.ok(f > 100 && f < 400, `a sideways drag moves the slider (to ${f} dyn)`);
    assert.match(await text(page, 'ctl-lateral-force-value'), /dyn left/);

    // Touch targets: every control on the screen is at least 44 px each way (its own box, its
    // label's, or the hit area around it).
    await page.evaluate(() => { document.querySelector('.app').style.paddingBottom = ''; scrollTo(0, 0); });
    const small = [];
    for (const screen of ['walk', 'steer']) {
      await goScreen(page, screen);
      small.push(...await page.evaluate(() => {
        const out = [];
        const controls = [...document.querySelectorAll('button, select, input, textarea, [role="tab"]')].filter((el) => el.getClientRects().length);
        for (const el of controls) {
          const target = el.matches('input[type="checkbox"], input[type="radio"]') ? el.closest('label') ?? el : el;
          target.scrollIntoView({ block: 'center' });
          const r = target.getBoundingClientRect();
          if (r.width >= 44 && r.height >= 44) continue;
          // A hit area larger than the box: the points 22 px around its centre still reach it.
          const cx = r.left + r.width / 2;
          const cy = r.top + r.height / 2;
          const hits = [[cx, cy - 21.5], [cx, cy + 21.5], [cx - 21.5, cy], [cx + 21.5, cy]].every(([x, y]) => {
            const hit = document.elementFromPoint(x, y);
            return hit && target.contains(hit);
          });
          if (!hits) out.push(`${el.id || el.outerHTML.slice(0, 50)}: ${Math.round(r.width)}x${Math.round(r.height)}`);
        }
        return out;
      }));
    }
    assert.deepEqual(small, [], 'touch targets smaller than 44 px');
  }, { viewport: { width: 820, height: 1180 }, touch: true });
});

// A tap has no hover before it, and the focus it gives the map picks the first cell: the cell
// read out and highlighted must still be the one tapped, which is the one loaded.
test('P4c. touch: a tapped cell of the figures map is the one read out and the one loaded', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page }) => {
    await page.selectOption('#fig-resolution', '10');
    await page.tap('#fig-run');
    await waitFor(async () => /^done/.test(await text(page, 'fig-status')), 60_000, { label: 'the panel' });
    await page.evaluate(() => document.addEventListener('quadturn-load', (e) => { window.__figLoad = e.detail; }));
    const box = await page.$eval('#fig-heatmap', (c) => {
      const r = c.getBoundingClientRect();
      const [x, y, w, h] = c.dataset.plot.split(' ').map(Number);
      return { x: r.left + x, y: r.top + y, w, h };
    });
    await page.touchscreen.tap(box.x + box.w * 0.65, box.y + box.h * 0.8);
    const loaded = await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'a quadturn-load event' });
    const readout = await text(page, 'fig-hover');
    const shown = Number(readout.match(/^propulsion (\d+) dyn/)?.[1]);
    assert.ok(loaded.propulsion > 34, `a cell right of the first column: ${loaded.propulsion} dyn`);
    assert.equal(shown, Math.round(loaded.propulsion), `the readout (${readout}) is the loaded cell's`);
    assert.match(readout, new RegExp(`body bending ${loaded.bending.toFixed(2)} rad`));
  }, { viewport: { width: 820, height: 1180 }, touch: true });
});

// ---------------------------------------------------------------- Reset all, projector, CSP

/** Every form control of every screen (the projector switch aside): id, value, checked. */
const controlsNow = (page) => page.evaluate(() => [...document.querySelectorAll('input, select, textarea')]
  .filter((e) => e.id !== 'contrast')
  .map((e) => [e.id || e.name, e.type === 'checkbox' || e.type === 'radio' ? e.checked : e.value]));

/** Move every form control of every screen away from what it shows now, as a person would
 * (input and change events), the projector switch aside; returns how many. */
const moveEveryControl = (page) => page.evaluate(() => {
  let n = 0;
  const fire = (e) => {
    e.dispatchEvent(new Event('input', { bubbles: true }));
    e.dispatchEvent(new Event('change', { bubbles: true }));
    n++;
  };
  for (const e of document.querySelectorAll('input, select, textarea')) {
    if (e.id === 'contrast') continue;
    if (e.type === 'checkbox') {
      e.checked = !e.checked;
    } else if (e.type === 'radio') {
      if (e.checked) continue;
      e.checked = true;
    } else if (e.tagName === 'SELECT') {
      const other = [...e.options].findIndex((o, i) => i !== e.selectedIndex && !o.disabled);
      if (other < 0) continue;
      e.selectedIndex = other;
    } else if (e.type === 'range') {
      e.value = String(Number(e.value) === Number(e.max) ? e.min : e.max);
    } else if (e.type === 'number') {
      e.value = String((Number(e.value) || 0) + 3);
    } else if (e.tagName === 'TEXTAREA') {
      e.value += ' ';
    } else {
      continue;
    }
    fire(e);
  }
  return n;
});

test('P5. Reset all restores every control of every screen (the goal\'s cruise, the sequence editor, the ghost\'s fields, the Figures form, the Tour), keeps projector mode, and cleans the address', { timeout: TEST_TIMEOUT }, async () => {
  // The defaults as a fresh page shows them.
  let fresh;
  let freshFigures;
  await withPage('?paused=1', async ({ page }) => {
    await page.waitForFunction(() => document.getElementById('fig-status').textContent === 'Not run yet.');
    fresh = await controlsNow(page);
    freshFigures = await page.$eval('#fig-form', (f) => [...f.elements].filter((e) => e.id).map((e) => [e.id, e.value, e.getAttribute('max')]));
  });
  await withPage('?propulsion=700&bending=-0.3&lateral-shift=0.2&speed=2&paused=1&projector=1#steer', async ({ page }) => {
    await page.click('#view-toggle');
    await page.click('#st-ghost');
    await page.click('#ghost-start');
    await page.click('#st-push');
    await page.click('#push-tool');
    await page.click('#play');
    await sleep(1000);
    // The Tour on its last step, the Figures screen on another body with a panel computed.
    await page.click('#tab-tour');
    for (let k = 0; k < 8; k++) if (!(await page.isDisabled('#tour-next'))) await page.click('#tour-next');
    await page.click('#tab-figures');
    await page.selectOption('#fig-body', 'cat');
    await page.selectOption('#fig-kind', 'lateral-shift');
    await page.selectOption('#fig-resolution', '10');
    await page.click('#fig-run');
    await page.waitForFunction(() => /^done/.test(document.getElementById('fig-status').textContent), null, { polling: 100, timeout: 60_000 });
    const moved = await moveEveryControl(page);
    const changed = (await controlsNow(page)).filter(([id, v]) => fresh.find(([f]) => f === id)?.[1] !== v).map(([id]) => id);
    assert.ok(changed.length >= 30 && changed.includes('steer-cruise') && changed.includes('seq-json'), `${moved} controls moved, ${changed.length} differ from a fresh page's: ${changed.join(' ')}`);
    assert.equal(await page.evaluate(() => document.documentElement.classList.contains('contrast')), true);

    await page.click('#reset-all');
    await sleep(300);
    // Read at once: the model walks on in real time while the checks below run.
    const since = await readNumber(page, 'out-time');
    const now = await controlsNow(page);
    const differ = now.filter(([id, v]) => fresh.find(([f]) => f === id)?.[1] !== v);
    assert.deepEqual(differ, [], 'every control as on a fresh page');
    assert.equal(now.length, fresh.length, 'the same controls');
    assert.equal(await page.isChecked('#contrast'), true, 'projector mode stays: it is how the room sees the page');
    assert.equal(await page.evaluate(() => getComputedStyle(document.documentElement).fontSize), '20px');
    assert.equal(await value(page, 'steer-cruise'), '330', 'the goal\'s cruise is the leg force again');
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'true', 'playing');
    assert.equal(await screenOf(page), 'walk', 'the first screen');
    assert.equal(await page.getAttribute('#tab-walk', 'aria-selected'), 'true');
    assert.equal(await page.getAttribute('#push-tool', 'aria-pressed'), 'false', 'no tool on the view');
    assert.equal(await page.isVisible('#tool-chip'), false);
    assert.equal(await page.isVisible('#view-panel'), false, 'menus closed');
    assert.equal(await text(page, 'ghost-status'), 'none', 'no ghost');
    assert.equal(await page.getAttribute('#st-goal', 'aria-selected'), 'true', 'the Goal tab of the steering tools');
    assert.equal(await text(page, 'tour-count'), 'Step 1 of 6', 'the Tour\'s first step');
    assert.ok(since < 1, `the model from the start (${since} s 0.3 s after Reset all)`);
    assert.equal(new URL(page.url()).search + new URL(page.url()).hash, '', 'the address without settings or screen');
    assert.equal(await mode(page), 'manual');
    const figuresForm = await page.$eval('#fig-form', (f) => [...f.elements].filter((e) => e.id).map((e) => [e.id, e.value, e.getAttribute('max')]));
    assert.deepEqual(figuresForm, freshFigures, 'the Figures form as on a fresh page: Table 1\'s mouse');
    assert.deepEqual(await Promise.all(['fig-status', 'fig-caption', 'fig-hover'].map((id) => text(page, id))), ['Not run yet.', '', 'No cell selected.'], 'nothing computed');
    // And a Goal tap now works on the view: the cruise it walks at is valid.
    await goScreen(page, 'steer');
    await page.click('#goal-tool');
    const v = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
    await page.mouse.click(v.left + v.width * 0.7, v.top + v.height * 0.3);
    await waitFor(async () => (await mode(page)) === 'goal', 5000, { label: 'a goal from a tap after Reset all', page });
  });
});

/** WCAG contrast ratio of two CSS colours 'rgb(r, g, b)'. */
function contrastRatio(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/\d+(\.\d+)?/g).slice(0, 3).map(Number).map((v) => {
      const s = v / 255;
      return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
  return (x + 0.05) / (y + 0.05);
}

test('P6. projector mode enlarges (root font 1.25x and more), draws the key in the view\'s palette, and focus rings keep 3:1 in both modes', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('', async ({ page }) => {
    const state = () => page.evaluate(() => {
      const trace = [...document.querySelectorAll('#key li')].find((li) => /path of the centre of mass/.test(li.textContent));
      const lines = [...document.querySelectorAll('#key li')].map((li) => {
        const s = li.querySelector('svg').getBoundingClientRect();
        const r = li.getBoundingClientRect();
        return { one: r.height < 2 * parseFloat(getComputedStyle(li).lineHeight || '20') + 2, same: Math.abs(s.top + s.height / 2 - (r.top + r.height / 2)) < 6 };
      });
      return {
        root: parseFloat(getComputedStyle(document.documentElement).fontSize),
        body: getComputedStyle(document.body).backgroundColor,
        trace: trace.querySelector('line').getAttribute('stroke'),
        dash: trace.querySelector('line').getAttribute('stroke-dasharray'),
        lines,
      };
    });
    await page.click('#view-toggle');
    const normal = await state();
    assert.equal(normal.trace, '#7a4fbf', 'the key\'s COM path is the view\'s purple, not black');
    assert.ok(normal.dash, 'and dashed, as drawn');
    assert.ok(normal.lines.every((l) => l.one && l.same), `each key entry keeps its swatch beside its words: ${JSON.stringify(normal.lines)}`);

    const ring = async () => {
      await page.focus('#reset-all');
      await page.keyboard.press('Shift+Tab');
      await page.keyboard.press('Tab');
      return page.evaluate(() => {
        const el = document.activeElement;
        const s = getComputedStyle(el);
        return { id: el.id, colour: s.outlineColor, width: parseFloat(s.outlineWidth), style: s.outlineStyle };
      });
    };
    const r1 = await ring();
    assert.equal(r1.id, 'reset-all');
    assert.ok(r1.style !== 'none' && r1.width >= 3, `a visible ring: ${JSON.stringify(r1)}`);
    const c1 = contrastRatio(r1.colour, normal.body);
    assert.ok(c1 >= 3, `focus ring ${r1.colour} on ${normal.body}: ${c1.toFixed(2)}:1`);

    await page.click('#contrast');
    const proj = await state();
    assert.ok(proj.root >= 1.25 * normal.root, `root font ${normal.root} -> ${proj.root} px`);
    assert.equal(proj.trace, '#ff66ff', 'the key follows the projector palette');
    const r2 = await ring();
    const c2 = contrastRatio(r2.colour, proj.body);
    assert.ok(c2 >= 3 && r2.width >= 3, `projector focus ring ${r2.colour} on ${proj.body}: ${c2.toFixed(2)}:1`);
    // Everything sized in rem grows with it: the measures and the buttons.
    const sizes = await page.evaluate(() => ({ measure: parseFloat(getComputedStyle(document.getElementById('out-speed')).fontSize), play: document.getElementById('play').getBoundingClientRect().height }));
    assert.ok(sizes.measure >= 1.25 * 24, `the speed reads at ${sizes.measure} px`);
    console.log(`projector: root ${normal.root} -> ${proj.root} px, speed measure ${sizes.measure} px; focus rings ${c1.toFixed(1)}:1 and ${c2.toFixed(1)}:1`);
  });
});

test('P7. the CSP, as served: strict directives, no inline script or style in the page, and enforced', { timeout: TEST_TIMEOUT }, async () => {
  const html = await (await fetch(`${base}index.html`)).text();
  const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]+)">/.exec(html);
  assert.ok(meta, 'a CSP meta element');
  const csp = Object.fromEntries(meta[1].split(';').map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
  assert.deepEqual(csp['default-src'], ["'self'"]);
  assert.deepEqual(csp['script-src'], ["'self'", "'wasm-unsafe-eval'"], 'scripts: this host only, and wasm');
  assert.deepEqual(csp['style-src'], ["'self'"], 'styles: this host only, no inline');
  assert.deepEqual(csp['connect-src'], ["'self'"]);
  assert.deepEqual(csp['object-src'], ["'none'"]);
  assert.deepEqual(csp['base-uri'], ["'self'"]);
  assert.deepEqual(csp['form-action'], ["'none'"]);
  assert.ok(!/unsafe-inline|unsafe-eval'/.test(meta[1].replace("'wasm-unsafe-eval'", '')), meta[1]);
  assert.ok(!/<script(?![^>]*\ssrc=)[^>]*>/i.test(html), 'no inline <script>');
  assert.ok(!/\sstyle="/i.test(html), 'no style= attribute');
  assert.ok(!/\son[a-z]+="/i.test(html), 'no on...= handler attribute');
  assert.ok(!/<style/i.test(html), 'no <style> element');

  const { page, close } = await loadPage('#steer');
  try {
    // Use the page a little (screens, a goal, projector), with no violation.
    await page.click('#steer-start');
    await page.click('#contrast');
    await goScreen(page, 'figures');
    await goScreen(page, 'walk');
    await sleep(500);
    assert.deepEqual(await cspViolations(page), [], 'no violation while in use');
    // And it is enforced: an inline script and an inline style are refused.
    const blocked = await page.evaluate(async () => {
      const s = document.createElement('script');
      s.textContent = 'window.__inline = 1;';
      document.head.append(s);
      const d = document.createElement('div');
      d.innerHTML = '<p id="inline-style" style="color: rgb(255, 0, 0)">x</p>';
      document.body.append(d);
      await new Promise((r) => setTimeout(r, 100));
      return { script: window.__inline === 1, colour: getComputedStyle(document.getElementById('inline-style')).color };
    });
    assert.equal(blocked.script, false, 'an inline script did not run');
    assert.notEqual(blocked.colour, 'rgb(255, 0, 0)', 'an inline style was not applied');
    const v = await cspViolations(page);
    assert.ok(v.some((x) => /^script-src/.test(x)) && v.some((x) => /^style-src/.test(x)), `violations reported: ${v.join(', ')}`);
  } finally {
    await close();
  }
  console.log(`csp: ${meta[1]}`);
});

// ---------------------------------------------------------------- the view, the speed, falls, presets

const COM_COLOUR = [192, 57, 43]; // draw.js PALETTE.normal.com, #c0392b

/** Pixels of the COM's colour within `radius` CSS px of the view's centre, and in all of it. */
function comPixels(page, radius) {
  return page.$eval('#view', (c, [rgb, radius]) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const dpr = c.width / c.clientWidth;
    let near = 0;
    let all = 0;
    for (let y = 0; y < c.height; y++) {
      for (let x = 0; x < c.width; x++) {
        const i = 4 * (y * c.width + x);
        if (d[i] !== rgb[0] || d[i + 1] !== rgb[1] || d[i + 2] !== rgb[2]) continue;
        all++;
        if (Math.hypot(x - c.width / 2, y - c.height / 2) <= radius * dpr) near++;
      }
    }
    return { near, all };
  }, [COM_COLOUR, radius]);
}

test('P8. follow keeps the animal in the middle; the whole-walk view keeps all of the walk in sight', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4', async ({ page }) => {
    await fastForward(page, 12);
    const follow = await comPixels(page, 30);
    assert.ok(follow.near > 20, `following: the COM is drawn in the middle (${JSON.stringify(follow)})`);
    await page.click('#view-toggle');
    await page.uncheck('#follow');
    await page.click('#view-toggle');
    await fastForward(page, 0.1);
    const whole = await comPixels(page, 30);
    assert.ok(whole.all > 5, `the whole walk: the COM is still drawn (${JSON.stringify(whole)})`);
    assert.equal(whole.near, 0, `the whole walk: the COM (about 100 cm along) is off the middle (${JSON.stringify(whole)})`);
    assert.ok(whole.all < follow.all, 'and smaller, at the larger scale');
    const x = await readNumber(page, 'out-position');
    assert.ok(x > 80, `walked ${x} cm`);
    await page.click('#view-toggle');
    await page.check('#follow');
    await fastForward(page, 0.1);
    assert.ok((await comPixels(page, 30)).near > 20, 'following again');
  }, { clock: true });
});

test('P9. the simulation speed scales simulated time: 4x runs 4 times as fast as 1x, 0.25x a quarter (within 5 %)', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('', async ({ page }) => {
    const simTime = async () => {
      await sleep(250); // a readout after the frames
      return readNumber(page, 'out-time');
    };
    const run = async (speed) => {
      await page.selectOption('#speed', speed);
      const t0 = await simTime();
      await page.evaluate(() => window.__frames(120, 1000 / 60)); // 2 s of frames at 60 Hz
      return (await simTime()) - t0;
    };
    await page.evaluate(() => window.__frames(1, 16));
    const one = await run('1');
    const four = await run('4');
    const quarter = await run('0.25');
    assert.ok(Math.abs(one - 2) <= 0.1, `1x: ${one} s of model time in 2 s of frames`);
    assert.ok(Math.abs(four / one - 4) <= 0.2, `4x: ${four} s against ${one} s (ratio ${(four / one).toFixed(3)})`);
    assert.ok(Math.abs(quarter / one - 0.25) <= 0.0125, `0.25x: ${quarter} s against ${one} s`);
    console.log(`speed: 2 s of frames -> ${one} s (1x), ${four} s (4x), ${quarter} s (0.25x)`);
  }, { clock: true });
});

test('P10. a fall is told in plain words on the view without moving anything; "Turn less" and "Reset" each lead to a walking model', { timeout: TEST_TIMEOUT }, async () => {
  // 1.5 rad of bending at 330 dyn falls (quadturn run --propulsion 330 --bending 1.5 --axial-shift 1:
  // support lost at 8.0 s); half of it, 0.75 rad, turns steadily (0.073 /cm).
  await withPage('?speed=4&propulsion=330&bending=1.5#steer', async ({ page }) => {
    const layout = () => page.evaluate(() => ['#view', '.pa-measures', '.pa-time', '#screen-steer'].map((s) => {
      const r = document.querySelector(s).getBoundingClientRect();
      return [Math.round(r.top), Math.round(r.left), Math.round(r.height)];
    }));
    const before = await layout();
    for (let k = 0; k < 15 && !(await page.isVisible('#failure')); k++) await fastForward(page, 2);
    assert.equal(await page.isVisible('#failure'), true, 'the model fell');
    const words = await text(page, 'failure-text');
    assert.match(words, /^Fell at t = [\d.]+ s: the body tipped over the edge of its support/, words);
    // The reason once, in the fall's box; the state says no more than that it fell, and the
    // measures nothing.
    assert.equal(await text(page, 'out-state'), 'Fell');
    for (const id of ['out-speed', 'out-curvature', 'out-radius']) assert.equal(await text(page, id), '–', `#${id} after the fall`);
    const told = await page.evaluate(() => [...document.querySelectorAll('body *')].filter((e) => e.children.length === 0 && e.getClientRects().length && /tipped over/.test(e.textContent)).length);
    assert.equal(told, 1, 'the reason is on the page once');
    assert.equal(await page.getAttribute('#failure', 'role'), 'alert');
    assert.ok(await inView(page, '#recover-backoff') && await inView(page, '#recover-reset'), 'the actions are on the view');
    const box = await page.$eval('#failure', (f) => f.closest('.pa-stage') !== null);
    assert.ok(box, 'the fall is told on the view');
    assert.deepEqual(await layout(), before, 'nothing moved when the fall was told');

    await page.click('#recover-backoff');
    await fastForward(page, 0.2);
    // Half the turn stands in its trial run off-screen: that is what it takes.
    assert.equal(Number(await value(page, 'ctl-bending')), 0.75, 'the turn halved');
    assert.match(await text(page, 'backoff-text'), /^The turn is down to half of what fell: that walked through a trial run of 40 s\.$/);
    assert.equal(await page.isVisible('#failure'), false);
    assert.ok((await readNumber(page, 'out-time')) < 1, 'from the start');
    await fastForward(page, 20);
    assert.equal(await page.isVisible('#failure'), false, 'walking, not fallen, 20 s on');
    assert.equal(await text(page, 'out-stage'), STARTED);
    const k = await readNumber(page, 'out-curvature');
    assert.ok(k > 0.03, `and turning left (${k} /cm)`);

    // A fall from a push, and Reset.
    await page.click('#st-push');
    await page.click('#push-tool');
    // From the view's lower left corner to the window's upper right: beyond the limit.
    const v = await page.$eval('#view', (c) => c.getBoundingClientRect().toJSON());
    await page.mouse.move(v.left + 5, v.bottom - 5);
    await page.mouse.down();
    await page.mouse.move(page.viewportSize().width - 5, 5, { steps: 8 });
    await page.mouse.up();
    assert.match(await text(page, 'push-status'), /^Push of 1000 g·cm\/s \(the limit\)/);
    for (let k2 = 0; k2 < 5 && !(await page.isVisible('#failure')); k2++) await fastForward(page, 1);
    assert.equal(await page.isVisible('#failure'), true, 'the strong push felled it');
    await page.click('#recover-reset');
    await fastForward(page, 15);
    assert.equal(await page.isVisible('#failure'), false, 'after Reset it walks');
    assert.equal(await text(page, 'out-stage'), STARTED);
    assert.ok((await readNumber(page, 'out-speed')) > 5, 'at its pace');
  }, { clock: true });
});

// The regimes the presets name (their descriptions, the paper's speed bands: below 5 cm/s,
// 5-15 cm/s, above 15 cm/s), each run far past its start-up and measured as the page shows it.
const REGIMES = {
  straight: { speed: [5, 15], curvature: (k) => Math.abs(k) < 0.01, says: 'straight' },
  'bending-slow': { speed: [0, 5], curvature: (k) => k > 0.05, says: 'a sharp left turn (> 0.05 /cm)' },
  'lateral-force-medium': { speed: [5, 15], curvature: (k) => k > 0.05, says: 'a left turn (> 0.05 /cm)' },
  'lateral-shift-fast': { speed: [15, 40], curvature: (k) => k > 0.03, says: 'a left turn (> 0.03 /cm)' },
  'bending-lateral-force': { speed: [0, 5], curvature: (k) => k > 0.05, says: 'a sharp left turn (> 0.05 /cm)' },
};

/** Run what the page has far past its start-up; its speed and curvature as the page shows them. */
async function walkOn(page, what, seconds = 24) {
  await fastForward(page, seconds, { chunk: 6 });
  assert.equal(await page.isVisible('#failure'), false, `${what} fell: ${await text(page, 'failure-text')}`);
  assert.equal(await text(page, 'out-stage'), STARTED, `${what}: past the start-up`);
  return { speed: await readNumber(page, 'out-speed'), curvature: await readNumber(page, 'out-curvature') };
}

/** Run a preset far past its start-up; its speed and curvature as the page shows them. */
async function presetRun(page, id) {
  await page.selectOption('#preset', id);
  const got = await walkOn(page, id);
  const r = REGIMES[id];
  assert.ok(got.speed >= r.speed[0] && got.speed <= r.speed[1], `${id}: speed ${got.speed} cm/s, the regime is ${r.speed[0]}-${r.speed[1]} cm/s`);
  assert.ok(r.curvature(got.curvature), `${id}: curvature ${got.curvature} /cm, the regime is ${r.says}`);
  return got;
}

test('P11. each preset is in the regime it names: speed band and turn, measured after the start-up', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4', async ({ page }) => {
    const ids = await page.$$eval('#preset option', (os) => os.map((o) => o.value).filter(Boolean));
    assert.deepEqual(ids, Object.keys(REGIMES), 'every preset has its regime here');
    const got = {};
    for (const id of ids) got[id] = await presetRun(page, id);
    console.log(`presets: ${Object.entries(got).map(([id, g]) => `${id} ${g.speed} cm/s ${g.curvature} /cm`).join('; ')}`);
  }, { clock: true });
});

// The combined preset must survive the page's start-up (three strides straight, three of ramp),
// not only the longer protocol (tests/presets.rs checks both natively and under Node).
// Its description's claim: sharper than the same bend alone (its controls without the lateral
// force, from a link).
test('P11b. the bending plus lateral force preset turns sharper than the same bend alone', { timeout: TEST_TIMEOUT }, async () => {
  let both;
  let bend;
  await withPage('?speed=4', async ({ page }) => {
    both = await presetRun(page, 'bending-lateral-force');
    // What its sliders show (toward the left: the preset turns left).
    bend = Object.fromEntries(await Promise.all(['propulsion', 'bending', 'axial-shift'].map(async (n) => [n, await page.$eval(`#ctl-${n}`, (i) => i.value)])));
  }, { clock: true });
  const link = `?speed=4&${Object.entries(bend).map(([n, v]) => `${n}=${v}`).join('&')}`;
  await withPage(link, async ({ page }) => {
    // From the page's own start (a link): the start, and 12 strides of 1.4 s to judge the turn.
    const alone = await walkOn(page, `the same bend alone (${link})`, 40);
    assert.ok(both.curvature > 1.1 * alone.curvature, `${both.curvature} against ${alone.curvature} /cm`);
  }, { clock: true });
});

// ---------------------------------------------------------------- the link: read once, written by Copy link, checked

test('P12. a bad speed in a link is reported with its value and the valid ones, and 1x used', { timeout: TEST_TIMEOUT }, async () => {
  for (const bad of ['3', 'fast', '']) {
    await withPage(`?speed=${bad}`, async ({ page }) => {
      assert.equal(await page.isVisible('#url-message'), true, `speed=${bad}: a message`);
      const msg = await text(page, 'url-message');
      assert.ok(msg.includes(`speed = "${bad}"`), `the message names speed and "${bad}": ${msg}`);
      assert.match(msg, /valid values are 0\.1, 0\.25, 0\.5, 1, 2, 4/);
      assert.equal(await value(page, 'speed'), '1', '1x instead');
    });
  }
  await withPage('?speed=0.25', async ({ page }) => {
    assert.equal(await page.isVisible('#url-message'), false, 'a good speed: no message');
    assert.equal(await value(page, 'speed'), '0.25');
  });
});

test('P13. paused=0 plays and paused=1 pauses; anything else is reported', { timeout: TEST_TIMEOUT }, async () => {
  const advances = async (page) => {
    const t0 = await readNumber(page, 'out-time');
    await sleep(1200);
    return (await readNumber(page, 'out-time')) > t0;
  };
  await withPage('?paused=0', async ({ page }) => {
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'true', 'paused=0: playing');
    assert.equal(await advances(page), true, 'paused=0: time runs');
    assert.equal(await page.isVisible('#url-message'), false);
  });
  await withPage('?paused=1', async ({ page }) => {
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false', 'paused=1: paused');
    assert.equal(await advances(page), false, 'paused=1: time stands');
  });
  await withPage('?paused=yes', async ({ page }) => {
    assert.match(await text(page, 'url-message'), /paused = "yes": valid values are 0 and 1/);
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'true', 'not paused by a bad value');
  });
});

test('P14. the address is written only by Copy link; its link restores the settings and the screen; the hash opens a screen', { timeout: TEST_TIMEOUT }, async () => {
  let link;
  await withPage('?speed=2', async ({ page }) => {
    const start = page.url();
    await setSlider(page, 'ctl-propulsion', 500);
    await page.selectOption('#speed', '4');
    await goScreen(page, 'steer');
    await sleep(300);
    assert.equal(page.url(), start, 'changes do not rewrite the address');
    await page.click('#contrast');
    await page.click('#play');
    link = await copyLink(page);
    const q = new URL(link).searchParams;
    assert.deepEqual([q.get('propulsion'), q.get('speed'), q.get('paused'), q.get('projector'), new URL(link).hash], ['500', '4', '1', '1', '#steer']);
  });
  await withPage(new URL(link).search + new URL(link).hash, async ({ page }) => {
    assert.equal(Number(await value(page, 'ctl-propulsion')), 500);
    assert.equal(await value(page, 'speed'), '4');
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false');
    assert.equal(await page.isChecked('#contrast'), true);
    assert.equal(await screenOf(page), 'steer');
    assert.equal(await page.isVisible('#url-message'), false);
  });
  await withPage('#figures', async ({ page }) => {
    assert.equal(await screenOf(page), 'figures');
    assert.equal(await page.isVisible('#fig-heatmap'), true);
    await page.evaluate(() => { location.hash = '#tour'; });
    await waitFor(async () => (await screenOf(page)) === 'tour', 5000, { label: 'the hash to open the tour' });
  });
  await withPage('#nowhere', async ({ page }) => {
    assert.equal(await screenOf(page), 'walk');
    assert.match(await text(page, 'url-message'), /"#nowhere" does not exist; the screens are #walk, #steer, #figures, #tour/);
  });
});

test('P15. Tab order follows the screen: down each column, then the next column to the right', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1', async ({ page }) => {
    for (const screen of ['walk', 'steer']) {
      await goScreen(page, screen); // the screen's tab has the focus: the first stop
      const stops = [await page.evaluate(() => {
        const r = document.activeElement.getBoundingClientRect();
        return { id: document.activeElement.id, x: Math.round(r.left), y: Math.round(r.top + r.height / 2) };
      })];
      for (let i = 0; i < 40; i++) {
        await page.keyboard.press('Tab');
        const s = await page.evaluate(() => {
          const el = document.activeElement;
          const r = el.getBoundingClientRect();
          return { id: el.id || el.tagName, x: Math.round(r.left), y: Math.round(r.top + r.height / 2) };
        });
        if (s.id === 'BODY' || stops.some((t) => t.id === s.id)) break;
        stops.push(s);
      }
      assert.ok(stops.length >= 12, `${screen}: ${stops.length} tab stops`);
      for (let i = 1; i < stops.length; i++) {
        const [a, b] = [stops[i - 1], stops[i]];
        const ok = b.y >= a.y - 8 || b.x >= a.x + 150; // centres: down (or along a row), or a column further right
        assert.ok(ok, `${screen}: Tab goes from #${a.id} (${a.x}, ${a.y}) back up to #${b.id} (${b.x}, ${b.y}): ${JSON.stringify(stops)}`);
      }
      const order = stops.map((s) => s.id);
      for (const [first, then] of [['tab-' + screen, 'play'], ['play', 'step'], ['step', 'reset'], ['reset', 'speed']]) {
        assert.ok(order.indexOf(first) >= 0 && order.indexOf(first) < order.indexOf(then), `${screen}: #${first} before #${then}: ${order.join(' ')}`);
      }
      if (screen === 'walk') assert.ok(order.indexOf('speed') < order.indexOf('ctl-propulsion'), 'the time controls, then the sliders');
    }
  });
});
