// End-to-end tests of the page (www/, built into dist/), in headless Chromium:
//
//   node --test tests/e2e/        or        node --test tests/e2e/e2e.test.mjs
//
// The harness (harness.mjs) serves QUADTURN_DIST (default: <repo>/dist) under the sub-path
// /sub/path/ on 127.0.0.1 and drives /usr/bin/chromium with playwright-core. This file: the
// model's controls, the keyboard, links, labels, the figures, goals, pushes, the ghost and
// sequences. page.mjs: the screens' fit, the embed, touch, Reset all, projector mode, the CSP
// and the regressions the earlier suite let through. Setup: (cd tests/e2e && npm ci);
// Chromium from Debian (apt-get install chromium).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { spawnSync } from 'node:child_process';
import {
  ROOT, ARTIFACTS, WAIT, TEST_TIMEOUT, origin, loadPage, withPage, text, readNumber, value, snapshot,
  failureText, sleep, waitFor, readSettled, setSlider, waitReadout, canvasStats, EXPECT_NO_FAILURE,
  goScreen, copyLink, fastForward, mode, STARTED,
} from './harness.mjs';
import { SUB } from './helpers.mjs';

// ---------------------------------------------------------------- the model's controls

test('1. loads under a sub-path without errors, failed requests or off-site requests', { timeout: TEST_TIMEOUT }, async () => {
  const { page, errors, requests, offsite, close } = await loadPage('');
  try {
    await sleep(2000); // let it run: errors during the first frames count too
    assert.equal(new URL(page.url()).pathname, `${SUB}index.html`);
    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
    assert.deepEqual(offsite, [], 'requests to other hosts');
    const bad = requests.filter((u) => !u.startsWith(origin + '/') && !/^(data|blob):/.test(u));
    assert.deepEqual(bad, [], 'every request must go to the test server');
    assert.ok(requests.some((u) => u.endsWith('.wasm')), `no .wasm was requested: ${requests.join(', ')}`);
  } finally {
    await close();
  }
});

test('2. the main and footfall canvases are drawn', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4', async ({ page }) => {
    await sleep(1000);
    const a = await canvasStats(page, 'view');
    assert.ok(a.width > 0 && a.height > 0 && !a.noContext, `#view has no 2-D content: ${JSON.stringify(a)}`);
    assert.ok(a.distinct >= 8, `#view has only ${a.distinct} distinct colours`);
    assert.ok(a.nonBackground > 0.005, `#view is almost blank: ${(a.nonBackground * 100).toFixed(3)}% drawn`);
    await sleep(1000);
    const b = await canvasStats(page, 'view');
    assert.notEqual(b.hash, a.hash, '#view did not change in 1 s of running (not animating?)');
    await sleep(2000);
    const f = await canvasStats(page, 'footfall');
    assert.ok(f.width > 0 && f.height > 0 && !f.noContext, `#footfall has no 2-D content: ${JSON.stringify(f)}`);
    assert.ok(f.distinct >= 3, `#footfall has only ${f.distinct} distinct colours`);
    assert.ok(f.nonBackground > 0.002, `#footfall is almost blank: ${(f.nonBackground * 100).toFixed(3)}% drawn`);
    await EXPECT_NO_FAILURE(page);
  });
});

const TURN_START = '?speed=4&axial-shift=1&propulsion=330';
const STEERING = { stage: STARTED };

// Bending 0.2 rad, not more: at propulsion 330 dyn the model itself falls from about 0.4 rad
// (`quadturn run --propulsion 330 --bending 0.4 --axial-shift 1` falls during settle).
test('3a. bending turns left, and right with #turn-right', { timeout: TEST_TIMEOUT }, async () => {
  await withPage(TURN_START, async ({ page }) => {
    await page.check('#turn-left');
    await setSlider(page, 'ctl-bending', 0.2);
    const left = await waitReadout(page, 'out-curvature', (v) => v > 0.02, 'to be > 0.02 (left bend)', STEERING);
    await page.check('#turn-right');
    assert.equal(await page.isChecked('#turn-left'), false);
    const right = await waitReadout(page, 'out-curvature', (v) => v < -0.02, 'to be < -0.02 (right bend)', STEERING);
    console.log(`bending 0.2 rad: curvature left ${left}, right ${right} /cm`);
  });
});

test('3b. lateral force turns', { timeout: TEST_TIMEOUT }, async () => {
  await withPage(TURN_START, async ({ page }) => {
    assert.equal(Number(await value(page, 'ctl-bending')), 0);
    await page.check('#turn-left');
    await setSlider(page, 'ctl-lateral-force', 150);
    const k = await waitReadout(page, 'out-curvature', (v) => v > 0.02, 'to be > 0.02 (lateral force 150)', STEERING);
    console.log(`lateral force 150 dyn: curvature ${k} /cm`);
  });
});

test('3c. lateral shift turns', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&propulsion=850&axial-shift=0.4', async ({ page }) => {
    await page.check('#turn-left');
    await setSlider(page, 'ctl-lateral-shift', 0.3);
    const k = await waitReadout(page, 'out-curvature', (v) => v > 0.01, 'to be > 0.01 (lateral shift 0.3)', STEERING);
    console.log(`lateral shift 0.3 cm at propulsion 850: curvature ${k} /cm`);
  });
});

test('3d. propulsion raises the speed', { timeout: TEST_TIMEOUT }, async () => {
  await withPage(TURN_START, async ({ page }) => {
    const v0 = await readSettled(page, 'out-speed');
    await setSlider(page, 'ctl-propulsion', 700);
    const v1 = await waitReadout(page, 'out-speed', (v) => v > 1.3 * v0, `to exceed 1.3 x ${v0}`);
    console.log(`propulsion 330 -> 700 dyn: speed ${v0} -> ${v1} cm/s`);
  });
});

test('3e. axial shift raises the stride frequency', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&propulsion=330&axial-shift=0', async ({ page }) => {
    const f0 = await readSettled(page, 'out-stride');
    await setSlider(page, 'ctl-axial-shift', 1);
    const f1 = await waitReadout(page, 'out-stride', (v) => v > 1.1 * f0, `to exceed 1.1 x ${f0}`);
    console.log(`axial shift 0 -> 1 cm: stride frequency ${f0} -> ${f1} Hz`);
  });
});

test('4. keyboard: Space pauses and resumes, "s" steps, "r" resets', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=1', async ({ page }) => {
    const time = () => readNumber(page, 'out-time');
    const pressed = () => page.getAttribute('#play', 'aria-pressed');
    const focusBody = () =>
      page.evaluate(() => {
        document.activeElement?.blur?.();
        document.body.focus();
      });
    await waitFor(async () => (await time()) > 0.3, WAIT, { label: 'time to advance', page });
    assert.equal(await pressed(), 'true', '#play aria-pressed while playing');

    await focusBody();
    await page.keyboard.press('Space');
    await waitFor(async () => (await pressed()) === 'false', 5000, { label: 'aria-pressed="false" after Space', page });
    await sleep(300);
    const t1 = await time();
    await sleep(1000);
    assert.equal(await time(), t1, 'time advanced while paused');

    // One step is small; if it is below the readout's resolution, a few more steps must show.
    let presses = 0;
    let t2 = t1;
    while (t2 === t1 && presses < 20) {
      await page.keyboard.press('s');
      presses++;
      await sleep(150);
      t2 = await time();
    }
    assert.ok(t2 > t1, `"s" x${presses} did not advance the time (${t1})`);
    assert.ok(t2 - t1 <= 0.1, `"s" x${presses} advanced the time by ${t2 - t1} s, not one small step`);
    assert.equal(await pressed(), 'false', '"s" must not start playing');
    await sleep(700);
    assert.equal(await time(), t2, 'time kept advancing after a single step');

    await page.keyboard.press('Space');
    await waitFor(async () => (await pressed()) === 'true', 5000, { label: 'aria-pressed="true" after Space', page });
    await waitFor(async () => (await time()) > t2 + 0.3, 5000, { label: 'time to advance after resuming', page });

    const t3 = await time();
    await page.keyboard.press('r');
    await waitFor(async () => (await time()) < Math.min(1, t3 - 0.2), 5000, { label: 'time back near 0 after "r"', page });
    console.log(`keyboard: paused at ${t1} s, ${presses} step(s) -> ${t2} s, reset from ${t3} s`);
  });
});

test('5. the URL sets the controls', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?propulsion=700&bending=-0.3&axial-shift=1&lateral-force=0', async ({ page }) => {
    assert.equal(Number(await value(page, 'ctl-propulsion')), 700);
    assert.equal(Number(await value(page, 'ctl-bending')), 0.3);
    assert.equal(await page.isChecked('#turn-right'), true, '#turn-right checked for bending < 0');
    assert.equal(await page.isChecked('#turn-left'), false);
    assert.equal(Number(await value(page, 'ctl-axial-shift')), 1);
    assert.equal(Number(await value(page, 'ctl-lateral-force')), 0);
    assert.equal(await page.isVisible('#url-message'), false, 'no #url-message for a good URL');
  });
  await withPage('?speed=2&paused=1', async ({ page }) => {
    assert.equal(await value(page, 'speed'), '2', '#speed from ?speed=2');
    assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'false', 'paused=1 starts paused');
    const t0 = await readNumber(page, 'out-time');
    await sleep(1000);
    assert.equal(await readNumber(page, 'out-time'), t0, 'time advanced with paused=1');
  });
});

test('6. a bad URL value is reported and the default used', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?bending=abc&propulsion=-5', async ({ page }) => {
    assert.equal(await page.isVisible('#url-message'), true, '#url-message must be visible');
    assert.equal(await page.getAttribute('#url-message', 'role'), 'status');
    const msg = await text(page, 'url-message');
    assert.match(msg, /bending/, `#url-message names bending: "${msg}"`);
    assert.match(msg, /propulsion/, `#url-message names propulsion: "${msg}"`);
    assert.equal(Number(await value(page, 'ctl-propulsion')), 330);
    assert.equal(Number(await value(page, 'ctl-bending')), 0);
  });
});

test('7. preset screenshot and perf readouts', { timeout: TEST_TIMEOUT }, async (t) => {
  await withPage('?speed=4', async ({ page }) => {
    await page.selectOption('#preset', 'lateral-force-medium');
    await waitFor(async () => Number(await value(page, 'ctl-lateral-force')) > 0, 5000, {
      label: 'preset lateral-force-medium to set a lateral force',
      page,
    });
    await sleep(4000);
    await EXPECT_NO_FAILURE(page);
    fs.mkdirSync(ARTIFACTS, { recursive: true });
    const file = path.join(ARTIFACTS, 'visualizer.png');
    await page.screenshot({ path: file }); // the window as a laptop shows it: 1366 x 768
    assert.ok(fs.statSync(file).size > 1000, 'screenshot written');
    t.diagnostic(`screenshot: ${path.relative(ROOT, file)} (${JSON.stringify(await snapshot(page))})`);
  });
  await withPage('?speed=1', async ({ page }) => {
    await sleep(5000);
    const model = await text(page, 'perf-model');
    const draw = await text(page, 'perf-draw');
    const ms = (s) => s.replace(/\s*ms$/, '');
    console.log(`perf: model ${ms(model)} ms/frame, draw ${ms(draw)} ms/frame`);
    for (const [name, s] of [['perf-model', model], ['perf-draw', draw]]) {
      assert.match(s, /^\d+(\.\d+)?\s*ms$/, `#${name} reads "${s}"`);
    }
  });
});

test('8. controls and readouts are labelled, sliders show value and unit', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1', async ({ page }) => {
    const units = {
      'ctl-propulsion': 'dyn',
      'ctl-bending': 'rad',
      'ctl-lateral-force': 'dyn',
      'ctl-lateral-shift': 'cm',
      'ctl-axial-shift': 'cm',
    };
    for (const [id, unit] of Object.entries(units)) {
      const info = await page.$eval(`#${id}`, (el) => ({
        type: el.type,
        labels: [...(el.labels || [])].map((l) => l.textContent.trim()).filter(Boolean),
        labelVisible: [...(el.labels || [])].some((l) => l.offsetParent !== null),
        outputs: [...document.querySelectorAll('output')]
          .filter((o) => o.htmlFor && [...o.htmlFor].includes(el.id))
          .map((o) => o.textContent.trim()),
      }));
      assert.equal(info.type, 'range', `#${id} is a range input`);
      assert.ok(info.labels.length > 0 && info.labelVisible, `#${id} has a visible label: ${JSON.stringify(info)}`);
      // The output may be tied by for= or just sit next to it; accept either but require value + unit.
      let out = info.outputs[0];
      if (out === undefined) {
        out = await page.$eval(`#${id}`, (el) => el.closest('div,li,fieldset,p,label')?.querySelector('output')?.textContent.trim());
      }
      assert.ok(out && out.includes(unit) && /\d/.test(out), `#${id} output "${out}" shows a value in ${unit}`);
    }
    // The plain labels keep the paper's words in the sliders' names, and the measures theirs.
    for (const [word, id] of [['propulsion', 'ctl-propulsion'], ['bending', 'ctl-bending'], ['lateral force', 'ctl-lateral-force'], ['lateral shift', 'ctl-lateral-shift'], ['axial shift', 'ctl-axial-shift']]) {
      const slider = page.getByRole('slider', { name: new RegExp(`\\b${word}\\b`) });
      assert.equal(await slider.count(), 1, `one slider named with "${word}"`);
      assert.equal(await slider.getAttribute('id'), id);
    }
    assert.equal(await page.$eval('#out-speed', (o) => o.labels[0].textContent.trim()), 'Speed');
    assert.equal(await page.$eval('#out-curvature', (o) => o.labels[0].textContent.trim()), 'Curvature');
    for (const id of ['out-time', 'out-speed', 'out-curvature', 'out-radius', 'out-stride', 'out-duty-lf', 'out-duty-rf', 'out-duty-lh', 'out-duty-rh', 'out-ratio-fore', 'out-ratio-hind', 'out-stage']) {
      const labels = await page.$eval(`#${id}`, (el) => [...(el.labels || [])].map((l) => l.textContent.trim()));
      assert.ok(labels.length > 0, `#${id} is labelled by a <label for>`);
    }
    assert.equal(await page.getAttribute('#failure', 'role'), 'alert');
    assert.equal(await page.isVisible('#failure'), false, '#failure hidden while walking');
    assert.deepEqual(
      await page.$$eval('#speed option', (os) => os.map((o) => o.value)),
      ['0.1', '0.25', '0.5', '1', '2', '4'],
    );
    assert.deepEqual(
      await page.$$eval('#preset option', (os) => os.map((o) => o.value)),
      ['', 'straight', 'bending-slow', 'lateral-force-medium', 'lateral-shift-fast', 'bending-lateral-force'],
    );
  });
});

// ---------------------------------------------------------------- the figures view

/** The heatmap's plot area in page coordinates (the page records it in data-plot, CSS px). */
async function plotBox(page) {
  return page.$eval('#fig-heatmap', (c) => {
    c.scrollIntoView({ block: 'center' });
    const r = c.getBoundingClientRect();
    const [x, y, w, h] = (c.dataset.plot || '').split(' ').map(Number);
    return { x: r.left + c.clientLeft + x, y: r.top + c.clientTop + y, w, h };
  });
}

/** Choose a sweep in the form, press Compute, wait for "done"; returns the status and what was seen on the way. */
async function runFigure(page, { kind, resolution, axialShift, timeout = 60_000 }) {
  await page.selectOption('#fig-kind', kind);
  await page.selectOption('#fig-resolution', String(resolution));
  await page.fill('#fig-axial-shift', String(axialShift));
  const start = Date.now();
  await page.click('#fig-run');
  const seen = new Set();
  const status = await waitFor(
    async () => {
      const s = await text(page, 'fig-status');
      seen.add(s);
      if (/error|cancelled/.test(s)) throw new Error(`#fig-status: ${s}`);
      return /^done/.test(s) ? s : false;
    },
    timeout,
    { label: '#fig-status to say "done"', interval: 100 },
  );
  return { status, seen: [...seen], wall: (Date.now() - start) / 1000 };
}

/** A download started by clicking `selector`, and the file's bytes. */
async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: WAIT }), page.click(selector)]);
  const file = await download.path();
  return { name: download.suggestedFilename(), bytes: fs.readFileSync(file) };
}

/** A sweep CSV file: its identity line, its header and its rows as objects by column name. */
function sweepCsv(text) {
  const lines = text.trim().split('\n');
  const header = lines[1].split(',');
  const rows = lines.slice(2).map((l) => Object.fromEntries(l.split(',').map((v, i) => [header[i], v])));
  return { identity: lines[0], header: lines[1], rows, fields: lines.slice(2).map((l) => l.split(',').length) };
}

/** `quadturn sweep ARGS` with the release CLI, and the file it writes. */
function cliSweep(args) {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'quadturn-e2e-')), 'sweep.csv');
  const bin = process.env.QUADTURN_BIN || path.join(ROOT, 'target/release/quadturn');
  const r = spawnSync(bin, ['sweep', ...args, '--out', out], { encoding: 'utf8', env: { ...process.env, RAYON_NUM_THREADS: '2' } });
  assert.equal(r.status, 0, `${bin} sweep: ${r.stderr}`);
  return fs.readFileSync(out, 'utf8');
}

test('9. figures view: a small grid completes, the heatmap is drawn, exports produce files', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page, errors }) => {
    // A bad axial shift is refused in the page, with a message, before any work.
    await page.fill('#fig-axial-shift', '5');
    await page.click('#fig-run');
    await waitFor(async () => /error.*axial/i.test(await text(page, 'fig-status')), 5000, { label: 'an axial-shift error in #fig-status' });
    // s is offered for pairs only.
    await page.selectOption('#fig-kind', 'bending+lateral-force');
    assert.equal(await page.isVisible('#fig-s'), true, '#fig-s visible for a pair');
    await page.selectOption('#fig-kind', 'lateral-force');
    assert.equal(await page.isVisible('#fig-s'), false, '#fig-s hidden for one strategy');

    const run = await runFigure(page, { kind: 'lateral-force', resolution: 10, axialShift: 1 });
    console.log(`figures: 10x10 panel: ${run.status} (${run.wall.toFixed(1)} s from the click)`);
    assert.ok(run.seen.some((s) => /^\d+ \/ 100 cells/.test(s)), `no progress seen: ${run.seen.join(' | ')}`);
    assert.equal(await page.$eval('#fig-progress', (p) => [p.value, p.max].join('/')), '100/100');
    assert.match(await text(page, 'fig-caption'), /of 100 cells stable/);

    const st = await canvasStats(page, 'fig-heatmap');
    assert.ok(st.width > 0 && st.height > 0 && !st.noContext, `#fig-heatmap has no 2-D content: ${JSON.stringify(st)}`);
    assert.ok(st.distinct >= 30, `#fig-heatmap has only ${st.distinct} distinct colours`);
    assert.ok(st.nonBackground > 0.2, `#fig-heatmap is mostly blank: ${(st.nonBackground * 100).toFixed(1)}% drawn`);

    const box = await plotBox(page);
    assert.ok(box.w > 100 && box.h > 100, `plot area ${JSON.stringify(box)}`);
    const mid = { x: box.x + box.w * 0.55, y: box.y + box.h * 0.45 };
    await page.mouse.move(mid.x, mid.y);
    const hover = await waitFor(async () => {
      const s = await text(page, 'fig-hover');
      return /curvature/.test(s) && s;
    }, 5000, { label: '#fig-hover to show a cell' });
    assert.match(hover, /propulsion \d+ dyn/);
    assert.match(hover, /lateral force \d+ dyn/);

    const csv = await downloadOf(page, '#fig-csv');
    assert.equal(csv.name, 'quadturn-sweep.csv');
    const file = sweepCsv(csv.bytes.toString('utf8'));
    assert.match(file.identity, /^# quadturn-sweep version=\S+ spec=[0-9a-f]{16} shard=1\/1 cells=100 rows=100 digest=[0-9a-f]{16} kind=lateral-force propulsion=\S+ intensity=\S+ axial-shift=1$/);
    assert.equal(file.rows.length, 100, `${file.rows.length} data rows`);
    assert.ok(file.fields.every((n) => n === file.header.split(',').length), 'every row has every column');
    const stable = file.rows.filter((r) => r.stable === 'true').length;
    assert.ok(stable > 0 && stable < 100, `${stable} stable cells of 100`);
    assert.ok(file.rows.every((r) => r.axial_shift === '1'), 'axial shift 1 in every row');
    // In cell order (propulsion, then intensity), whatever order the workers finished in.
    assert.deepEqual(file.rows.map((r) => Number(r.cell)), [...Array(100).keys()], 'rows in cell order');
    // The browser's cells are the native sweep's: the same file as `quadturn sweep`, byte for byte.
    const native = cliSweep(['--strategy', 'lateral-force', '--propulsion', '34:1350:10', '--intensity', '0:500:10', '--axial-shift', '1']);
    assert.equal(csv.bytes.toString('utf8'), native, 'the page exports what quadturn sweep writes');
    console.log(`figures: CSV ${file.rows.length} rows, ${stable} stable, byte for byte the native sweep's`);
    // The same grid on three workers (so columns arrive in another order): the same CSV, byte for byte.
    const again = await page.evaluate(async () => {
      const { SweepPool } = await import('./js/figures/sweep-pool.js');
      const { makeGrid, toCsv } = await import('./js/figures/sweep-grid.js');
      const { default: init, strategies } = await import('./pkg/quadturn.js');
      await init();
      const grid = makeGrid({ kind: 'lateral-force', n: 10, axialShift: 1, s: null }, strategies());
      const results = [];
      const pool = new SweepPool(3);
      try {
        await pool.run(grid.request, grid.n, (col, r) => { results[col] = r; });
      } finally {
        pool.terminate();
      }
      return { csv: toCsv(grid, results) };
    });
    assert.equal(again.csv, csv.bytes.toString('utf8'), 'a 3-worker run gives the same CSV');

    const png = await downloadOf(page, '#fig-png');
    assert.equal(png.name, 'quadturn-sweep.png');
    assert.ok(png.bytes.length > 1000, `PNG of ${png.bytes.length} bytes`);
    assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
    fs.mkdirSync(ARTIFACTS, { recursive: true });
    fs.writeFileSync(path.join(ARTIFACTS, 'figures-sweep.png'), png.bytes);

    // A click loads the cell into the live model: its sliders take the cell's values.
    const before = Number(await value(page, 'ctl-lateral-force'));
    await page.evaluate(() => document.addEventListener('quadturn-load', (e) => { window.__figLoad = e.detail; }));
    await page.mouse.click(mid.x, mid.y);
    const detail = await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'a quadturn-load event' });
    assert.ok(detail['lateral-force'] > 0, `cell lateral force ${detail['lateral-force']}`);
    // The slider snaps to its step (10 dyn): within half a step of the cell's value.
    const force = await waitFor(async () => {
      const v = Number(await value(page, 'ctl-lateral-force'));
      return Math.abs(v - detail['lateral-force']) <= 5 && { v };
    }, 5000, { label: '#ctl-lateral-force to take the cell value' });
    assert.notEqual(force.v, before, '#ctl-lateral-force changed');
    assert.ok(Math.abs(Number(await value(page, 'ctl-propulsion')) - detail.propulsion) <= 5, '#ctl-propulsion took the cell value');
    assert.equal(Number(await value(page, 'ctl-axial-shift')), 1);
    // It says what the model took: the sliders' values, not the cell's unrounded ones.
    // (After what the figure says of a cell that fell or made no steady turn.)
    assert.match(await text(page, 'fig-loaded'), new RegExp(`^(This cell [^.]+\\. )?Loaded into the model, on the sliders' steps: propulsion ${await value(page, 'ctl-propulsion')} dyn · lateral force ${force.v} dyn\\.$`));
    assert.equal(await page.isVisible('#fig-watch'), true, 'a way to see the cell walk');
    assert.equal(await page.evaluate(() => document.body.dataset.screen), 'figures', 'loading a cell keeps the figures on screen');
    console.log(`figures: loaded cell ${JSON.stringify(detail)} -> slider lateral force ${force.v} dyn`);

    // Keyboard: arrows move the highlighted cell, the readout follows, Enter loads it.
    await page.focus('#fig-heatmap');
    const h0 = await text(page, 'fig-hover');
    await page.keyboard.press('ArrowUp');
    const h1 = await text(page, 'fig-hover');
    assert.notEqual(h1, h0, 'ArrowUp moved the cell');
    assert.match(h1, /curvature/);
    await page.evaluate(() => { window.__figLoad = null; });
    await page.keyboard.press('Enter');
    const up = await waitFor(() => page.evaluate(() => window.__figLoad), 5000, { label: 'Enter to load the cell' });
    assert.ok(up['lateral-force'] > detail['lateral-force'], `the cell above has more force: ${up['lateral-force']}`);
    // "Watch it walk": the Walk and turn screen, with the cell's controls on its sliders.
    await page.click('#fig-watch');
    await waitFor(() => page.evaluate(() => document.body.dataset.screen === 'walk'), 5000, { label: 'the walk screen' });
    assert.equal(await page.isVisible('#view'), true);
    assert.ok(Math.abs(Number(await value(page, 'ctl-lateral-force')) - up['lateral-force']) <= 5, 'the loaded cell is on the sliders');

    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
  });
});

test('9b. figures view: the body control runs the panel on a cat-sized body in its own units, and its cells are read, not loaded', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page, errors }) => {
    const options = await page.$$eval('#fig-body option', (os) => os.map((o) => o.value));
    assert.deepEqual(options, ['shrew', 'mouse', 'rat', 'guinea-pig', 'cat']);
    assert.equal(await page.inputValue('#fig-body'), 'mouse', "Table 1's mouse by default");
    assert.equal(await page.isVisible('#fig-body-hint'), false);
    await page.selectOption('#fig-body', 'cat');
    // The axial shift keeps its share of the limb's reach D, the maxima are the cat's.
    const axial = Number(await page.inputValue('#fig-axial-shift'));
    assert.ok(axial > 3 && axial < 4, `axial shift ${axial} cm for the cat`);
    assert.match(await page.$eval('#fig-kind option[value="lateral-force"]', (o) => o.textContent), /0 to 80,000 dyn/);
    assert.match(await text(page, 'fig-body-hint'), /^Table 1's mouse scaled to 4000 g \(allometric rule\): L [\d.]+, H [\d.]+, h [\d.]+ cm\.$/);
    const run = await runFigure(page, { kind: 'lateral-force', resolution: 10, axialShift: axial });
    console.log(`figures: 10x10 cat panel: ${run.status}`);
    const caption = await text(page, 'fig-caption');
    assert.match(caption, /^Lateral force, 0 to 80,000 dyn on a body of 4000 g .*propulsion 5440–216,000 dyn .*of 100 cells stable\. Colour: steady turns only, 0 to 0\.14 \/cm, the scale every panel of this body shares\. Dashed: the paper's 5 and 15 cm\/s for the mouse, at the same Froude number \(12\.2 and 36\.5 cm\/s\)\.$/);
    const stable = Number(caption.match(/(\d+) of 100 cells stable/)[1]);
    assert.ok(stable > 10, `${stable} stable cells on the cat`);
    // A click reads the cell but leaves the live model (the mouse) alone.
    let loads = 0;
    await page.exposeFunction('__countLoad', () => { loads++; });
    await page.evaluate(() => document.addEventListener('quadturn-load', () => window.__countLoad()));
    const box = await plotBox(page);
    await page.mouse.click(box.x + box.w * 0.75, box.y + box.h * 0.5);
    assert.match(await text(page, 'fig-hover'), /propulsion [\d,]+ dyn/);
    assert.match(await text(page, 'fig-loaded'), /^Not loaded: the live model walks the mouse of Table 1, not the 4000 g body\.$/);
    assert.equal(loads, 0, 'no quadturn-load for another body');
    assert.equal(await page.isVisible('#fig-watch'), false);
    // The CSV is the cat's sweep: its identity line, the header, 100 rows at the cat's propulsion.
    const download = await downloadOf(page, '#fig-csv');
    assert.equal(download.name, 'quadturn-sweep-cat.csv', 'the file says whose sweep it is');
    const csv = download.bytes.toString();
    const lines = csv.trim().split('\n');
    assert.equal(lines.length, 102);
    // ... byte for byte what `quadturn sweep` writes for the same grid on the same body.
    const plan = await page.evaluate(async (shift) => {
      const m = await import(new URL('pkg/quadturn.js', location.href).href);
      return m.panelPlan({ kind: 'lateral-force', n: 10, axialShift: shift, mass: 4000 });
    }, axial);
    const b = plan.body;
    const native = cliSweep([
      '--strategy', 'lateral-force', '--propulsion', `${plan.propulsion[0]}:${plan.propulsion[9]}:10`, '--intensity', `0:${plan.maxima['lateral-force']}:10`,
      '--axial-shift', String(axial), '--length', String(b.length), '--height', String(b.height), '--half-width', String(b.halfWidth),
      '--max-displacement', String(b.maxDisplacement), '--mass', String(b.mass), '--friction', String(b.friction), '--dt', String(plan.dt),
    ]);
    assert.equal(csv, native, "the cat's CSV is the CLI's sweep of the cat");
    // Back to the mouse: Table 1's shift again, and the mouse's maxima; going round the bodies
    // does not round the shift again at every step.
    for (const b of ['mouse', 'shrew', 'mouse', 'rat', 'guinea-pig', 'mouse']) await page.selectOption('#fig-body', b);
    assert.equal(Number(await page.inputValue('#fig-axial-shift')), 1);
    await page.selectOption('#fig-body', 'cat');
    assert.equal(Number(await page.inputValue('#fig-axial-shift')), axial, 'the same cat shift after the round');
    await page.selectOption('#fig-body', 'mouse');
    assert.match(await page.$eval('#fig-kind option[value="lateral-force"]', (o) => o.textContent), /0 to 500 dyn/);
    // A shift beyond the cat's range is refused, naming the parameter and the cat's range.
    await page.selectOption('#fig-body', 'cat');
    await page.fill('#fig-axial-shift', '9');
    await page.click('#fig-run');
    await waitFor(async () => /^error: invalid axial-shift = 9: valid range is from 0 to 7\.1/.test(await text(page, 'fig-status')), 5000, { label: 'the axial-shift error for the cat' });
    assert.equal(await page.getAttribute('#fig-axial-shift', 'aria-invalid'), 'true');
    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
  });
});

test('10. figures view: a 40 x 40 panel in Web Workers (timing)', { timeout: 120_000 }, async () => {
  await withPage('?paused=1#figures', async ({ page, errors }) => {
    const run = await runFigure(page, { kind: 'lateral-force', resolution: 40, axialShift: 1, timeout: 60_000 });
    const m = /^done: 1600 cells in ([\d.]+) s \((\d+) workers\)$/.exec(run.status);
    assert.ok(m, `#fig-status: "${run.status}"`);
    const seconds = Number(m[1]);
    // The same panel natively on two threads, in the same run: the figure the page aims at (a
    // benchmark printed, not asserted: these machines are shared).
    const t0 = performance.now();
    cliSweep(['--strategy', 'lateral-force', '--propulsion', '34:1350:40', '--intensity', '0:500:40', '--axial-shift', '1']);
    const native = (performance.now() - t0) / 1000;
    console.log(`figures: 40x40 panel in ${seconds.toFixed(1)} s (${m[2]} workers); ${run.wall.toFixed(1)} s from the click as the test saw it; `
      + `natively on 2 threads ${native.toFixed(2)} s (the process), browser / native = ${(seconds / native).toFixed(2)}`);
    assert.ok(run.seen.filter((s) => /^\d+ \/ 1600 cells/.test(s)).length >= 3, `fills in progressively: ${run.seen.join(' | ')}`);
    assert.ok(seconds < 30, `40 x 40 took ${seconds} s`);
    const st = await canvasStats(page, 'fig-heatmap');
    assert.ok(st.distinct >= 30, `#fig-heatmap has only ${st.distinct} distinct colours`);

    // Cancel ends the run and keeps the columns already done (whole columns of 40). Another
    // axial shift: the workers, kept from the last run, would give its cells again at once.
    await page.fill('#fig-axial-shift', '0.8');
    await page.click('#fig-run');
    await waitFor(async () => {
      const m = /^(\d+) \/ 1600 cells/.exec(await text(page, 'fig-status'));
      return m && Number(m[1]) >= 80;
    }, WAIT, { label: 'a few columns of the second run', interval: 50 });
    await page.click('#fig-cancel');
    const cancelled = await text(page, 'fig-status');
    const kept = /^cancelled: (\d+) \/ 1600 cells kept/.exec(cancelled);
    assert.ok(kept, `#fig-status after Cancel: "${cancelled}"`);
    assert.ok(Number(kept[1]) < 1600 && Number(kept[1]) % 40 === 0, `kept ${kept[1]} cells`);
    await sleep(500);
    assert.equal(await text(page, 'fig-status'), cancelled, 'nothing arrives after Cancel');
    const csv = await downloadOf(page, '#fig-csv');
    assert.equal(sweepCsv(csv.bytes.toString('utf8')).rows.length, Number(kept[1]), 'the CSV holds the kept cells');
    console.log(`figures: ${cancelled}`);

    // A worker's error comes back as an error, not silence; the worker stays for the next run.
    const message = await page.evaluate(async () => {
      const { SweepPool } = await import('./js/figures/sweep-pool.js');
      const pool = new SweepPool(2);
      try {
        await pool.run({ kind: 'lateral-force', n: 2, axialShift: 5 }, 1, () => {});
        return 'resolved';
      } catch (e) {
        const after = [];
        await pool.run({ kind: 'lateral-force', n: 2, axialShift: 0 }, 2, (col, results) => after.push(`${col}: ${results.length}`));
        return `col ${e.col}: ${e.message}; then ${after.sort().join(', ')}`;
      } finally {
        pool.terminate();
      }
    });
    assert.match(message, /^col 0: invalid axial-shift = 5: valid range is .*; then 0: 2, 1: 2$/, `the pool's rejection: ${message}`);
    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
  });
});

// ---------------------------------------------------------------- goals, pushes, ghost, sequences

/** Pixels of #view whose colour is exactly one of `colours` ('#rrggbb'), optionally within
 * `radius` CSS px of the client point `at`. Exact matches only: the inside of a stroke, not
 * its antialiased edges. */
function colourPixels(page, colours, { at = null, radius = 0 } = {}) {
  return page.$eval('#view', (c, { colours, at, radius }) => {
    const want = new Set(colours.map((h) => parseInt(h.slice(1), 16)));
    const dpr = c.width / c.clientWidth;
    const r = c.getBoundingClientRect();
    let x0 = 0, y0 = 0, x1 = c.width, y1 = c.height;
    let cx = 0, cy = 0, rr = 0;
    if (at) {
      cx = (at.x - r.left - c.clientLeft) * dpr;
      cy = (at.y - r.top - c.clientTop) * dpr;
      rr = radius * dpr;
      x0 = Math.max(0, Math.floor(cx - rr)); x1 = Math.min(c.width, Math.ceil(cx + rr));
      y0 = Math.max(0, Math.floor(cy - rr)); y1 = Math.min(c.height, Math.ceil(cy + rr));
    }
    if (x1 <= x0 || y1 <= y0) return 0;
    const d = c.getContext('2d').getImageData(x0, y0, x1 - x0, y1 - y0).data;
    let n = 0;
    for (let y = y0; y < y1; y++) {
      for (let x = x0; x < x1; x++) {
        if (at && Math.hypot(x - cx, y - cy) > rr) continue;
        const i = 4 * ((y - y0) * (x1 - x0) + (x - x0));
        if (d[i + 3] === 255 && want.has((d[i] << 16) | (d[i + 1] << 8) | d[i + 2])) n++;
      }
    }
    return n;
  }, { colours, at, radius });
}

/** The main canvas's box (client px), its centre and its CSS px per world cm when following. */
async function viewBox(page) {
  const b = await page.$eval('#view', (c) => {
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft, y: r.top + c.clientTop, w: c.clientWidth, h: c.clientHeight };
  });
  return { ...b, cx: b.x + b.w / 2, cy: b.y + b.h / 2, perCm: Math.min(b.w, b.h) / 20 };
}

/** A pointer drag on the view from `from` by (dx, dy) client px, in small moves like a hand. */
async function dragOnView(page, from, dx, dy) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx, from.y + dy, { steps: 10 });
  await page.mouse.up();
}

const sweepWorkers = (page) => page.workers().filter((w) => w.url().endsWith('/js/figures/sweep-worker.js'));

test('10c. figures view: the workers are warm before Compute and serve run after run; a Cancel replaces only the busy ones', { timeout: 120_000 }, async () => {
  await withPage('?paused=1#figures', async ({ page, errors }) => {
    // Warm once the screen is shown: one worker per core (2 to 8), each instantiated and past
    // its throwaway column, before anyone presses Compute.
    const screen = '#screen-figures';
    await page.waitForSelector(`${screen}[data-pool="ready"]`, { timeout: WAIT });
    const warm = sweepWorkers(page);
    const size = Number(await page.getAttribute(screen, 'data-workers'));
    assert.ok(size >= 2 && size <= 8, `data-workers = ${size}`);
    assert.equal(warm.length, size, `${warm.length} sweep workers running for a pool of ${size}`);

    // A run on the warm pool, and another: the same workers, none started for them.
    for (const axialShift of [1, 1.5]) {
      const run = await runFigure(page, { kind: 'lateral-force', resolution: 10, axialShift });
      assert.match(run.status, new RegExp(`^done: 100 cells in [\\d.]+ s \\(${Math.min(size, 10)} workers\\)$`));
      assert.deepEqual(sweepWorkers(page), warm, 'the pool kept its workers');
    }
    assert.equal(await page.getAttribute(screen, 'data-pool'), 'ready');

    // Cancel mid-run: the busy workers are replaced and warmed again at once; the pool serves
    // the next Compute, whose cells are the CLI's.
    await page.selectOption('#fig-resolution', '40');
    await page.fill('#fig-axial-shift', '0.6');
    await page.click('#fig-run');
    await waitFor(async () => /^\d+ \/ 1600 cells/.test(await text(page, 'fig-status')), WAIT, { label: 'the 40 x 40 run under way', interval: 50 });
    await page.click('#fig-cancel');
    assert.match(await text(page, 'fig-status'), /^cancelled: \d+ \/ 1600 cells kept/);
    await waitFor(async () => sweepWorkers(page).some((w) => !warm.includes(w)), WAIT, { label: 'replacement workers' });
    await page.waitForSelector(`${screen}[data-pool="ready"]`, { timeout: WAIT });
    await waitFor(() => sweepWorkers(page).length === size, WAIT, { label: `${size} sweep workers after the Cancel` });

    const run = await runFigure(page, { kind: 'lateral-force', resolution: 10, axialShift: 0.4 });
    assert.match(run.status, /^done: 100 cells in/);
    const csv = await downloadOf(page, '#fig-csv');
    const native = cliSweep(['--strategy', 'lateral-force', '--propulsion', '34:1350:10', '--intensity', '0:500:10', '--axial-shift', '0.4']);
    assert.equal(csv.bytes.toString('utf8'), native, 'after a Cancel, the CSV is still the native sweep byte for byte');
    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
  });
});

/** "x, y cm" as the readout writes it (a minus sign for negatives). */
const parsePosition = (shown) => shown.replace(/\u2212/g, '-').replace(/\s*cm$/, '').split(',').map(Number);
const position = async (page) => parsePosition(await text(page, 'out-position'));
const locked = (page) => page.$eval('#manual-controls', (f) => f.disabled);
/** The five sliders' values and the turn direction, as shown. */
const sliders = (page) => page.evaluate(() => ({
  ...Object.fromEntries([...document.querySelectorAll('.slider input')].map((i) => [i.id, i.type === 'checkbox' ? i.checked : i.value])),
  right: document.getElementById('turn-right').checked,
}));

// The controller's configuration colours on white (draw.js PALETTE.normal.tags, tags 1-5).
const TAG_COLOURS = ['#d55e00', '#0072b2', '#009e73', '#cc79a7', '#e69f00'];
const GOAL_COLOUR = '#0b7a3e';
const PUSH_COLOUR = '#d6006f';

test('12a. goal steering: the corner course with the "best" policy is reached, the trace coloured by strategy, the sliders handed back', { timeout: TEST_TIMEOUT }, async () => {
  // The test drives the animation clock: between its steps the model stands still, so that what
  // the sliders show and what the model applies can be compared at one moment.
  await withPage('?speed=4#steer', async ({ page }) => {
    await fastForward(page, 2);
    assert.equal(await mode(page), 'manual');
    assert.equal(await colourPixels(page, TAG_COLOURS), 0, 'no controller colours on the trace before a goal');
    assert.equal(await page.isVisible('#steer-status'), false, 'no goal status without a goal');
    await page.selectOption('#steer-course', 'corner');
    await page.selectOption('#steer-policy', 'best');
    assert.equal(await page.isChecked('#steer-adapt'), true, 'the best policy adapts its speed by default');
    await page.click('#steer-start');
    await fastForward(page, 0.5);
    assert.equal(await mode(page), 'goal');
    assert.equal(await locked(page), true, 'the sliders take no input while the controller steers');
    assert.match(await text(page, 'out-state'), /^To the goal, \d+\s?%: /);

    // On the Walk and turn screen, the locked sliders say why, with a Stop beside them.
    await goScreen(page, 'walk');
    assert.equal(await page.isVisible('#manual-note'), true, 'the page says why the sliders are locked');
    assert.equal(await page.isVisible('#manual-stop'), true, 'Stop is next to the locked sliders');
    assert.equal(await page.isEnabled('#manual-stop'), true);
    const note = await page.$eval('#manual-note', (n) => n.getBoundingClientRect().bottom);
    const first = await page.$eval('#ctl-propulsion', (n) => n.getBoundingClientRect().top);
    assert.ok(first - note < 150, `Stop is right above the sliders (${first - note} px)`);
    await goScreen(page, 'steer');

    const configs = new Set();
    const progress = [];
    let announced = '';
    for (let k = 0; k < 120 && !announced; k++) {
      await fastForward(page, 0.5);
      const c = await text(page, 'steer-config');
      if (c !== '–') configs.add(c);
      const p = await readNumber(page, 'steer-progress');
      if (Number.isFinite(p)) progress.push(p);
      const a = await text(page, 'steer-announce');
      if (/^Goal reached in/.test(a)) announced = a;
      assert.equal(await failureText(page), null, 'the model fell');
    }
    assert.ok(announced, `the corner course was reached: ${JSON.stringify(await snapshot(page))}`);
    assert.equal(await page.getAttribute('#steer-announce', 'role'), 'status');
    assert.equal(await text(page, 'steer-progress'), 'reached');
    assert.ok(progress.length >= 3 && progress[0] < 50, `progress seen: ${progress.join(', ')}`);
    assert.ok(progress.every((p, i) => i === 0 || p >= progress[i - 1] - 1), `progress never goes back: ${progress.join(', ')}`);
    const time = await readNumber(page, 'steer-time');
    assert.ok(time > 1 && time < 60, `time to goal ${time} s`);
    assert.ok(configs.size >= 1 && !configs.has('fell'), `strategies seen: ${[...configs].join(', ')}`);
    const names = await page.$$eval('#steer-legend li', (ls) => ls.map((l) => l.textContent.trim()));
    for (const c of configs) assert.ok(names.includes(c), `"${c}" is in the trace legend (${names.join(', ')})`);
    assert.equal(await page.isVisible('#steer-legend-box'), true, 'the trace legend is shown');
    const coloured = await colourPixels(page, TAG_COLOURS);
    assert.ok(coloured > 100, `only ${coloured} trace pixels in controller colours`);

    // Reached: manual control again by itself, the sliders free and showing the controls in use.
    assert.equal(await mode(page), 'manual', 'the goal hands back once reached');
    assert.equal(await locked(page), false, 'the sliders are handed back');
    assert.equal(await page.isDisabled('#steer-stop'), true, 'nothing to stop once reached');
    assert.match(announced, /The sliders are yours again\.$/);
    const handed = await sliders(page);
    // What the model applies now, as a ghost started here takes it (Simulation.readout().applied).
    await page.click('#st-ghost');
    await page.click('#ghost-start');
    const applied = await page.$$eval('#ghost-controls input', (is) => Object.fromEntries(is.map((i) => [i.id.replace('ghost-', ''), Number(i.value)])));
    await page.click('#ghost-remove');
    await page.click('#st-goal');
    const steps = await page.$$eval('.slider input[type="range"]', (is) => Object.fromEntries(is.map((i) => [i.id.replace('ctl-', ''), Number(i.step)])));
    for (const [name, v] of Object.entries(applied)) {
      const turning = ['bending', 'lateral-force', 'lateral-shift'].includes(name);
      const sign = turning ? (handed.right ? -1 : 1) * (handed[`ctl-${name}-against`] ? -1 : 1) : 1;
      const slider = sign * Number(handed[`ctl-${name}`]);
      assert.ok(Math.abs(slider - v) <= steps[name] / 2 + 1e-9, `the ${name} slider (${slider}) shows the control in use (${v})`);
    }
    await fastForward(page, 2);
    assert.deepEqual(await sliders(page), handed, 'and keep them: nothing takes them back');
    assert.match(await text(page, 'out-state'), /^(Settling: \d+ of 12 strides|Turning steadily, radius [\d.]+ cm (left|right)|Walking straight) \(goal reached in/);
    await EXPECT_NO_FAILURE(page);
    console.log(`goal: corner with "best" in ${time} s simulated, strategies ${[...configs].join(' / ')}; handed back ${JSON.stringify(applied)}; ${announced}`);
  }, { clock: true });
});

test('12a2. Stop and Reset during a goal return to manual control', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4#steer', async ({ page }) => {
    await fastForward(page, 2);
    await page.selectOption('#steer-course', 'circle');
    await page.click('#steer-start');
    await fastForward(page, 2);
    assert.equal(await mode(page), 'goal');
    // Reset: manual control from the start, not the goal again.
    await page.click('#reset');
    await fastForward(page, 0.3);
    assert.equal(await mode(page), 'manual', 'Reset during a goal: manual control');
    assert.equal(await locked(page), false);
    assert.ok((await readNumber(page, 'out-time')) < 1, 'the model started again');
    assert.equal(await colourPixels(page, [GOAL_COLOUR]), 0, 'no course drawn after the reset');
    assert.equal(await page.isDisabled('#steer-stop'), true);
    // Stop: manual control from here.
    await page.click('#steer-start');
    await fastForward(page, 3);
    assert.equal(await mode(page), 'goal');
    await page.click('#steer-stop');
    await fastForward(page, 0.3);
    assert.equal(await mode(page), 'manual', 'Stop: manual control');
    assert.equal(await locked(page), false, 'Stop hands the sliders back');
    assert.ok((await readNumber(page, 'out-time')) > 3, 'Stop does not reset');
  }, { clock: true });
});

test('12b. with the goal tool, a click on the view places a point target there, and the model goes to it; without it, a click does nothing', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4&paused=1#steer', async ({ page }) => {
    const v = await viewBox(page);
    // 10 cm ahead and 6 cm to the left of the COM, which the paused view keeps at its centre.
    const at = { x: v.cx + 10 * v.perCm, y: v.cy - 6 * v.perCm };
    const mirror = { x: v.cx - 10 * v.perCm, y: v.cy + 6 * v.perCm };
    await page.mouse.click(at.x, at.y);
    await sleep(300);
    assert.equal(await mode(page), 'manual', 'a click without the goal tool is no goal');
    await page.click('#goal-tool');
    assert.equal(await page.getAttribute('#goal-tool', 'aria-pressed'), 'true');
    assert.equal(await page.isVisible('#tool-chip'), true, 'the view says which tool is on');
    await page.mouse.click(at.x, at.y);
    await waitFor(async () => (await mode(page)) === 'goal', 5000, { label: '#out-mode to read "goal" after a click', page });
    assert.equal(await value(page, 'steer-course'), 'point', 'a click chooses the point course');
    assert.equal(await page.isVisible('#steer-status'), true, 'the goal status is shown');
    await sleep(200);
    const here = await colourPixels(page, [GOAL_COLOUR], { at, radius: 14 });
    const there = await colourPixels(page, [GOAL_COLOUR], { at: mirror, radius: 14 });
    assert.ok(here > 10, `the goal marker is drawn where the click was (${here} pixels)`);
    assert.equal(there, 0, 'no goal marker at the mirror point');
    const [x0, y0] = await position(page);

    // The position the readout showed with the announcement: the page writes both in one update,
    // and the model walks on (round and round, with the controls the pilot last chose), so a
    // position read a poll later can be anywhere on that circle.
    await page.evaluate(() => {
      const said = document.getElementById('steer-announce');
      new MutationObserver(() => {
        if (/^Goal reached in/.test(said.textContent) && window.reachedAt === undefined) {
          window.reachedAt = document.getElementById('out-position').textContent;
        }
      }).observe(said, { childList: true, characterData: true, subtree: true });
    });
    await page.click('#play');
    await waitFor(async () => /^Goal reached in/.test(await text(page, 'steer-announce')), WAIT, { label: 'the point target to be reached', page });
    const [x1, y1] = parsePosition(await page.evaluate(() => window.reachedAt));
    const moved = Math.hypot(x1 - x0, y1 - y0);
    assert.ok(y1 - y0 > 1.5 && x1 - x0 > 4, `the model went ahead and to the left: (${x0}, ${y0}) -> (${x1}, ${y1})`);
    await page.click('#tool-done');
    assert.equal(await page.getAttribute('#goal-tool', 'aria-pressed'), 'false', 'Done turns the tool off');
    console.log(`goal: point target by click reached after ${await text(page, 'steer-time')}, moved ${moved.toFixed(1)} cm`);
  });
});

test('12c. with the push tool, a drag on the view pushes the body; a very strong push makes it fall', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=1#steer', async ({ page }) => {
    // Time and position from one readout (they are written together), x along the walk.
    const snap = () => page.evaluate(() => {
      const n = (id) => parseFloat(document.getElementById(id).textContent.replace(/\u2212/g, '-'));
      return { t: n('out-time'), x: n('out-position') };
    });
    await page.click('#st-push');
    await waitFor(async () => (await text(page, 'out-stage')) === STARTED, WAIT, { label: 'the start-up to end', page });
    const view = await viewBox(page);
    // Without the tool, a drag is nothing.
    await dragOnView(page, { x: view.cx + 2 * view.perCm, y: view.cy + 3 * view.perCm }, -5 * view.perCm, 0);
    assert.equal(await text(page, 'push-status'), '', 'a drag without the push tool is no push');
    await page.click('#push-tool');
    assert.equal(await page.getAttribute('#push-tool', 'aria-pressed'), 'true');
    // The walk's own speed, from two positions a second apart: a push is measured against it.
    const s0 = await snap();
    await sleep(1000);
    const s1 = await snap();
    const v = (s1.x - s0.x) / (s1.t - s0.t);
    assert.ok(v > 5, `walking along +x at ${v} cm/s`);
    await sleep(1000);
    const s2 = await snap();
    const drift = s1.x + v * (s2.t - s1.t) - s2.x;
    assert.ok(Math.abs(drift) < 0.4, `unpushed, the walk keeps its pace (${drift.toFixed(2)} cm off)`);

    // A 5-cm drag to the left of the screen: 125 g·cm/s backward, against the walk.
    await dragOnView(page, { x: view.cx + 2 * view.perCm, y: view.cy + 3 * view.perCm }, -5 * view.perCm, 0);
    const s3 = await snap();
    const pushed = await text(page, 'push-status');
    assert.match(pushed, /^Push of 125 g·cm\/s, Δv 5\.0 cm\/s backward, at t = [\d.]+ s: watching/, `a 5-cm drag: ${pushed}`);
    await sleep(1500);
    const s4 = await snap();
    const lag = s3.x + v * (s4.t - s3.t) - s4.x;
    assert.ok(lag > 0.5, `the push set the body back: ${lag.toFixed(2)} cm behind its pace`);
    const outcome = await waitFor(async () => {
      const s = await text(page, 'push-status');
      return /recovered|fell/.test(s) && s;
    }, 10_000, { label: 'the push outcome' });
    assert.match(outcome, /the gait recovered/);
    await EXPECT_NO_FAILURE(page);
    console.log(`push: ${pushed.replace(/: watching.*/, '')}: ${lag.toFixed(2)} cm behind the walk's pace 1.5 s later (unpushed: ${drift.toFixed(2)}); ${outcome.replace(/.*: /, '')}`);

    // While a drag is under way, its arrow is drawn; released, it is gone.
    await page.mouse.move(view.cx, view.cy);
    await page.mouse.down();
    await page.mouse.move(view.cx + 4 * view.perCm, view.cy - 4 * view.perCm, { steps: 5 });
    await sleep(200);
    const arrow = await colourPixels(page, [PUSH_COLOUR]);
    await page.keyboard.press('Escape'); // cancels the drag: no push
    await page.mouse.up();
    await sleep(200);
    assert.ok(arrow > 50, `the drag's arrow is drawn (${arrow} pixels)`);
    assert.equal(await colourPixels(page, [PUSH_COLOUR]), 0, 'no arrow after the drag ends');
    assert.equal(await text(page, 'push-status'), outcome, 'Escape cancels the push');

    // From the view's lower right corner to beyond the window's upper left: more than the limit,
    // backward and to the left. (A forward-leaning 40 cm/s push is walked off at some stride
    // phases under the default hybrid extension limit; backward and sideways ones never are.)
    await dragOnView(page, { x: view.x + view.w - 5, y: view.y + view.h - 5 }, -(view.x + view.w + 300), -(view.y + view.h + 300));
    const hard = await text(page, 'push-status');
    assert.match(hard, /^Push of 1000 g·cm\/s \(the limit\)/, `a drag far beyond the limit is capped: ${hard}`);
    // Simulated time, not wall time, decides the fall: on a loaded machine the page may run
    // slower than real time, so allow for it.
    const fell = await waitFor(() => failureText(page), 30_000, { label: 'a fall after the strong push' });
    assert.match(fell, /Fell at t = [\d.]+ s: the body/);
    await waitFor(async () => /the model fell/.test(await text(page, 'push-status')), 5000, { label: 'the push status to report the fall' });
    console.log(`push: ${hard.replace(/, at t.*/, '')} -> ${fell}`);
  });
});

test('12d. a ghost forks the model, runs beside it with its own controls or policy, and goes', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4#steer', async ({ page }) => {
    await page.click('#st-ghost');
    assert.equal(await text(page, 'ghost-status'), 'none');
    assert.equal(await page.isDisabled('#ghost-remove'), true, 'nothing to remove yet');
    await waitFor(async () => (await text(page, 'out-stage')) === STARTED, WAIT, { label: 'the start-up to end', page });
    await page.click('#ghost-start');
    const t = async () => Number((/t = ([\d.]+) s/.exec(await text(page, 'ghost-status')) ?? [])[1]);
    await waitFor(async () => /^running: t = /.test(await text(page, 'ghost-status')), 5000, { label: 'the ghost to run', page });
    const t1 = await t();
    await waitFor(async () => (await t()) > t1 + 0.5, 5000, { label: 'the ghost\'s time to advance', page });
    assert.equal(await page.isVisible('#ghost-form'), true, 'the ghost\'s controls are offered');
    assert.equal(Number(await value(page, 'ghost-propulsion')), 330, 'prefilled from the model');

    // Its own controls: a lateral force turns the ghost while the model walks straight on.
    await page.fill('#ghost-lateral-force', '200');
    await page.click('#ghost-apply');
    // The ghost's status words its verdict: a steady turn with its radius.
    const k = await waitFor(async () => {
      const m = /[Tt]urning steadily, radius ([\d.]+) cm left/.exec(await text(page, 'ghost-status'));
      return m && 1 / Number(m[1]) > 0.03 && 1 / Number(m[1]);
    }, WAIT, { label: 'the ghost to turn', page });
    const main = await waitReadout(page, 'out-curvature', (v) => Math.abs(v) < 0.01, 'to read a straight walk (the model itself)');
    assert.equal(await text(page, 'out-state'), 'Walking straight');
    await page.fill('#ghost-bending', '9');
    await page.click('#ghost-apply');
    assert.match(await text(page, 'ghost-message'), /bending/, 'a bad ghost control is reported');

    await page.click('#ghost-remove');
    assert.equal(await text(page, 'ghost-status'), 'none');
    assert.equal(await page.isVisible('#ghost-form'), false);
    assert.equal(await page.isDisabled('#ghost-remove'), true);

    // During a goal: the ghost runs the same course with another policy.
    await page.click('#st-goal');
    await page.selectOption('#steer-course', 'corner');
    await page.selectOption('#steer-policy', 'fixed:lateral-force');
    await page.click('#steer-start');
    await waitFor(async () => (await mode(page)) === 'goal', 5000, { label: 'the goal to start', page });
    await page.click('#st-ghost');
    assert.equal(await page.isDisabled('#ghost-policy'), false, 'a policy for the ghost is offered during a goal');
    await page.selectOption('#ghost-policy', 'best');
    await page.click('#ghost-start');
    const status = await waitFor(async () => {
      const s = await text(page, 'ghost-status');
      return /progress \d+\s?%/.test(s) && s;
    }, 5000, { label: 'the ghost to follow the course', page });
    assert.equal(await page.isDisabled('#ghost-apply'), true, 'the ghost\'s fields are off while its controller drives it');
    assert.equal(await mode(page), 'goal', 'the model still follows its goal');
    console.log(`ghost: lateral force 200 -> curvature ${k} /cm (model ${main}); with a goal: ${status}`);
    await page.click('#ghost-remove');
    assert.equal(await text(page, 'ghost-status'), 'none');
  });
});

test('12e. a schedule runs from a reset and its steps apply at their times', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=4#steer', async ({ page }) => {
    await page.click('#st-seq');
    // Errors are shown, and nothing is reset or started.
    await page.fill('#seq-json', '{"steps": [');
    await page.click('#seq-run');
    assert.match(await text(page, 'seq-error'), /not valid JSON/);
    await page.fill('#seq-json', '{"steps": [{"t": 1, "set": {"bending": 5}}]}');
    await page.click('#seq-run');
    const err = await text(page, 'seq-error');
    assert.match(err, /steps\[0\]\.set\.bending/, `the error names the step and field: ${err}`);
    assert.match(err, /valid range/, err);
    assert.equal(await page.isVisible('#seq-error'), true);
    assert.equal(await mode(page), 'manual');

    await page.selectOption('#seq-example', 'zigzag');
    const schedule = JSON.parse(await value(page, 'seq-json'));
    const times = schedule.steps.map((s) => s.t);
    assert.ok(times.length >= 3 && times.every(Number.isFinite), `zigzag has timed steps: ${times}`);
    await sleep(2000); // let time pass, so that "from reset" shows
    const before = await readNumber(page, 'out-time');
    await page.click('#seq-run');
    assert.equal(await page.isVisible('#seq-error'), false, 'a good schedule clears the error');
    await waitFor(async () => (await mode(page)) === 'schedule', 5000, { label: '#out-mode to read "schedule"', page });
    const after = await readNumber(page, 'out-time');
    assert.ok(before > 5 && after < Math.min(3, before - 2), `the run starts from a reset: t = ${before} s before, ${after} s after`);
    assert.equal(await locked(page), true, 'the sliders follow the schedule');

    const seen = { left: 0, right: 0 };
    await waitFor(async () => {
      const f = Number(await value(page, 'ctl-lateral-force'));
      if (f >= 150) seen[(await page.isChecked('#turn-right')) ? 'right' : 'left']++;
      return /^done/.test(await text(page, 'seq-status'));
    }, 40_000, { label: 'the schedule to finish', page, interval: 150 });
    assert.ok(seen.left > 0 && seen.right > 0, `the sliders showed the force to the left and to the right: ${JSON.stringify(seen)}`);
    const items = await page.$$eval('#seq-applied li', (ls) => ls.map((l) => l.textContent.trim()));
    assert.equal(items.length, times.length, items.join('\n'));
    const at = items.map((s, i) => {
      const m = /^step (\d+) \(t = ([\d.]+) s\): applied at t = ([\d.]+) s/.exec(s);
      assert.ok(m, `item ${i}: "${s}"`);
      assert.equal(Number(m[1]), i + 1, `steps listed in order: ${s}`);
      assert.equal(Number(m[2]), times[i], `the trigger as written: ${s}`);
      return Number(m[3]);
    });
    for (let i = 0; i < times.length; i++) {
      assert.ok(Math.abs(at[i] - times[i]) <= 0.02, `step ${i + 1} applied at ${at[i]} s, its trigger is t = ${times[i]} s`);
    }
    assert.equal(await page.isDisabled('#seq-stop'), true, 'nothing to stop once done');
    await waitFor(async () => (await mode(page)) === 'manual', 5000, { label: '#out-mode back to "manual" once done', page });
    assert.equal(await locked(page), false, 'the sliders are handed back once the schedule is done');
    assert.equal(Number(await value(page, 'ctl-lateral-force')), 0, 'from where the schedule left the controls');
    await EXPECT_NO_FAILURE(page);
    console.log(`sequence: zigzag applied at ${at.join(', ')} s (triggers ${times.join(', ')} s)`);
  });
});

// ---------------------------------------------------------------- antagonistic configurations

/** A turning slider's value text, its "against the turn" box and the link's value for it. */
async function turningState(page, name) {
  return {
    slider: Number(await value(page, `ctl-${name}`)),
    text: await text(page, `ctl-${name}-value`),
    against: await page.isChecked(`#ctl-${name}-against`),
  };
}

// At 850 dyn and 1 cm axial shift, 50 dyn of lateral force alone turns left by 0.009 /cm; with
// 0.4 cm of lateral shift the same way 0.059 /cm, against it -0.036 /cm (`quadturn run
// --propulsion 850 --lateral-force 50 --lateral-shift -0.4 --axial-shift 1`): the sign of the
// curvature shows which sign reached the model.
test('11a. "against the turn" sends a negative lateral shift while lateral force turns left; the link round-trips', { timeout: TEST_TIMEOUT }, async () => {
  let link;
  // At 0.6 cm of axial shift both signs of the shift stand at 850 dyn (at 1 cm, under the default
  // hybrid extension limit, the cooperative one falls).
  await withPage('?speed=4&propulsion=850&axial-shift=0.6&lateral-force=50', async ({ page }) => {
    assert.equal(await page.isChecked('#turn-left'), true);
    await setSlider(page, 'ctl-lateral-shift', 0.4);
    const along = await waitReadout(page, 'out-curvature', (v) => v > 0.03, 'to be > 0.03 (both toward the left)', STEERING);
    // The box is reached and set from the keyboard, and says which control it belongs to.
    const box = page.getByRole('checkbox', { name: 'Lateral shift against the turn' });
    assert.equal(await box.count(), 1, 'one checkbox named "Lateral shift against the turn"');
    await box.focus();
    await page.keyboard.press('Space');
    assert.equal(await box.isChecked(), true, 'Space checked the box');
    assert.equal(await page.isChecked('#turn-left'), true, 'the turn direction stays left');
    const shift = await turningState(page, 'lateral-shift');
    const force = await turningState(page, 'lateral-force');
    // The link, from Copy link (the address is not rewritten on every change).
    const before = page.url();
    link = new URL(await copyLink(page)).search;
    assert.notEqual(page.url(), before, 'Copy link wrote the address');
    const q = new URLSearchParams(link);
    assert.deepEqual([shift.slider, shift.text, q.get('lateral-shift')], [0.4, '0.40 cm right (against the turn)', '-0.4']);
    assert.deepEqual([force.text, force.against, q.get('lateral-force')], ['50 dyn left', false, '50']);
    const against = await waitReadout(page, 'out-curvature', (v) => v < -0.015, 'to be < -0.015 (the shift against the force)', STEERING);
    console.log(`antagonistic: lateral force 50 dyn left with lateral shift 0.4 cm left: ${along} /cm; against, to the right: ${against} /cm`);
  });
  // The shared link: the same signed values, the same turn direction and boxes.
  await withPage(`${link}&paused=1`, async ({ page }) => {
    assert.equal(await page.isChecked('#turn-left'), true);
    const shift = await turningState(page, 'lateral-shift');
    assert.deepEqual([shift.slider, shift.text, shift.against], [0.4, '0.40 cm right (against the turn)', true]);
    const force = await turningState(page, 'lateral-force');
    assert.deepEqual([force.slider, force.text, force.against], [50, '50 dyn left', false]);
    assert.equal(await page.isVisible('#url-message'), false, 'no #url-message for a good link');
  });
  // The first non-zero of bending, lateral force and lateral shift sets the turn direction.
  await withPage('?paused=1&lateral-force=-100&lateral-shift=0.3&bending=0', async ({ page }) => {
    assert.equal(await page.isChecked('#turn-right'), true, 'lateral force < 0: a right turn');
    const force = await turningState(page, 'lateral-force');
    assert.deepEqual([force.text, force.against], ['100 dyn right', false]);
    const shift = await turningState(page, 'lateral-shift');
    assert.deepEqual([shift.text, shift.against], ['0.30 cm left (against the turn)', true]);
    assert.equal((await turningState(page, 'bending')).against, false, 'a zero is never against');
    // Turning the other way mirrors everything: each control keeps its side relative to the turn.
    await page.check('#turn-left');
    const url = new URL(await copyLink(page)).searchParams;
    assert.deepEqual([url.get('lateral-force'), url.get('lateral-shift')], ['100', '-0.3']);
  });
});

test('11b. figures view: lateral force against lateral shift, 10 x 10, signed curvature on a diverging scale', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?paused=1#figures', async ({ page, errors }) => {
    const kind = 'lateral-force-vs-lateral-shift';
    assert.match(await page.$eval(`#fig-kind option[value="${kind}"]`, (o) => o.textContent), /against lateral shift \(opposed signs\)/);
    await page.selectOption('#fig-kind', kind);
    assert.equal(await page.isVisible('#fig-s'), true, '#fig-s is offered for the opposed pair');
    await page.fill('#fig-s', '0.5');
    // At 0.6 cm of axial shift the shift wins at high speed (at 1 cm, under the default hybrid
    // extension limit, it is too weak to turn the model right).
    const run = await runFigure(page, { kind, resolution: 10, axialShift: 0.6 });
    console.log(`antagonistic figure: 10x10 panel: ${run.status} (${run.wall.toFixed(1)} s from the click)`);
    assert.equal(await page.$eval('#fig-progress', (p) => [p.value, p.max].join('/')), '100/100');
    const caption = await text(page, 'fig-caption');
    assert.match(caption, /Lateral force against lateral shift at s = 0\.5/);
    assert.match(caption, /curvature \+ left, \u2212 right/);
    assert.match(caption, /of 100 cells stable/);
    const st = await canvasStats(page, 'fig-heatmap');
    assert.ok(st.distinct >= 30 && st.nonBackground > 0.2, `#fig-heatmap: ${JSON.stringify(st)}`);

    // The cells as computed: the force positive, the shift negative, turns to both sides.
    const csv = await downloadOf(page, '#fig-csv');
    const { rows } = sweepCsv(csv.bytes.toString('utf8'));
    assert.equal(rows.length, 100);
    assert.ok(rows.every((r) => Number(r.lateral_force) >= 0 && Number(r.lateral_shift) <= 0 && r.lateral_shift !== '-0'), 'force >= 0, shift <= 0, no -0');
    // Steady turns only: a stable cell that is no steady turn carries a dot at its centre.
    const turns = rows.map((r, i) => ({ col: Math.floor(i / 10), row: i % 10, force: Number(r.lateral_force), k: r.steady === 'true' ? Number(r.curvature) : NaN }));
    // The sharpest steady turn each way with some lateral force (so the turn direction is left
    // and the shift is against it).
    const sharpest = (sign) => turns.filter((c) => c.force > 0 && sign * c.k > 0.005).sort((a, b) => sign * (b.k - a.k))[0];
    const left = sharpest(1);
    const right = sharpest(-1);
    assert.ok(left && right, `a left and a right turn among the cells: ${JSON.stringify(turns.filter((c) => Number.isFinite(c.k)))}`);

    // Their colours: reddish for the left turn, bluish for the right, either side of white.
    const box = await plotBox(page);
    const centre = (c) => ({ x: box.x + (c.col + 0.5) * (box.w / 10), y: box.y + box.h - (c.row + 0.5) * (box.h / 10) });
    const colour = (c) => page.$eval('#fig-heatmap', (el, [col, row]) => {
      const [x, y, w, h] = el.dataset.plot.split(' ').map(Number);
      const dpr = el.width / el.clientWidth;
      const px = Math.round((x + (col + 0.5) * (w / 10)) * dpr);
      const py = Math.round((y + h - (row + 0.5) * (h / 10)) * dpr);
      return [...el.getContext('2d').getImageData(px, py, 1, 1).data.slice(0, 3)];
    }, [c.col, c.row]);
    const [lr, , lb] = await colour(left);
    const [rr, , rb] = await colour(right);
    assert.ok(lr >= lb + 5, `the left turn (${left.k} /cm) is drawn red: red ${lr}, blue ${lb}`);
    assert.ok(rb >= rr + 5, `the right turn (${right.k} /cm) is drawn blue: red ${rr}, blue ${rb}`);

    // Hover says the signs; a click loads them into the sliders.
    await page.mouse.move(centre(right).x, centre(right).y);
    const hover = await waitFor(async () => {
      const s = await text(page, 'fig-hover');
      return /right turn/.test(s) && s;
    }, 5000, { label: '#fig-hover to show the right-turning cell' });
    assert.match(hover, /lateral force \d+ dyn left/);
    assert.match(hover, /lateral shift \u22120\.\d\d cm right/);
    assert.match(hover, /curvature \u22120\.\d{4} 1\/cm \(right turn\)/);
    await page.evaluate(() => document.addEventListener('quadturn-load', (e) => { window.__figLoad = e.detail; }));
    await page.mouse.click(centre(right).x, centre(right).y);
    const detail = await waitFor(() => page.evaluate(() => window.__figLoad ?? null), 5000, { label: 'a quadturn-load event' });
    assert.ok(detail['lateral-force'] > 0 && detail['lateral-shift'] < 0, `signed cell controls: ${JSON.stringify(detail)}`);
    await waitFor(async () => (await page.isChecked('#ctl-lateral-shift-against')) && Number(await value(page, 'ctl-lateral-force')) > 0, 5000, {
      label: 'the sliders to take the cell: lateral shift against the turn',
    });
    assert.equal(await page.isChecked('#turn-left'), true, 'lateral force > 0 comes first: a left turn');
    assert.match(await text(page, 'ctl-lateral-shift-value'), /cm right \(against the turn\)$/);
    const url = new URL(await copyLink(page)).searchParams;
    assert.ok(Number(url.get('lateral-shift')) < 0 && Number(url.get('lateral-force')) > 0, `link ${page.url()}`);
    console.log(`antagonistic figure: loaded ${JSON.stringify(detail)}; hover "${hover}"`);
    assert.deepEqual(errors, [], 'console errors / page errors / failed requests');
  });
});

test('12f. goal, push, ghost and sequence controls are labelled and work from the keyboard', { timeout: TEST_TIMEOUT }, async () => {
  await withPage('?speed=2#steer', async ({ page }) => {
    const unlabelled = await page.$$eval('.steer, .push, .ghost, .sequence', (boxes) => boxes.flatMap((b) => [...b.querySelectorAll('input, select, textarea, button, output, progress')]
      .filter((el) => (el.tagName === 'BUTTON' ? !el.textContent.trim() : !(el.labels?.length || el.getAttribute('aria-labelledby') || el.getAttribute('aria-label'))))
      .map((el) => el.id || el.outerHTML.slice(0, 60))));
    assert.deepEqual(unlabelled, [], 'every control and readout has a label');
    await waitFor(async () => (await text(page, 'out-stage')) === STARTED, WAIT, { label: 'the start-up to end', page });

    // The steering tools are tabs: the arrow keys move between them.
    await page.focus('#st-goal');
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'st-push', 'ArrowRight moves to the Push tab');
    assert.equal(await page.isVisible('#box-push'), true, 'and shows its panel');
    assert.equal(await page.isVisible('#box-goal'), false);
    await page.focus('#push-left');
    await page.keyboard.press('Enter');
    assert.match(await text(page, 'push-status'), /^Push of 100 g·cm\/s, Δv 4\.0 cm\/s to the left, at t = /);
    await page.focus('#push-right');
    await page.keyboard.press('Space');
    assert.match(await text(page, 'push-status'), /^Push of 100 g·cm\/s, Δv 4\.0 cm\/s to the right, at t = /);

    // The point course from the keyboard: a point ahead and to the right, typed in.
    await page.focus('#st-push');
    await page.keyboard.press('ArrowLeft');
    assert.equal(await page.isVisible('#box-goal'), true, 'ArrowLeft back to the Goal tab');
    await page.focus('#steer-course');
    await page.selectOption('#steer-course', 'point');
    assert.equal(await page.isVisible('#steer-ahead'), true, 'the point course asks where');
    assert.equal(await page.isVisible('#steer-radius'), false, 'and no radius');
    await page.fill('#steer-left', '-12');
    await page.focus('#steer-start');
    await page.keyboard.press('Enter');
    await waitFor(async () => (await mode(page)) === 'goal', 5000, { label: 'the goal to start from the keyboard', page });
    const h0 = await readNumber(page, 'out-heading');
    const h1 = await waitReadout(page, 'out-heading', (h) => h < h0 - 10, `to turn right of ${h0}°`);
    await page.focus('#steer-stop');
    await page.keyboard.press('Enter');
    await waitFor(async () => (await mode(page)) === 'manual', 5000, { label: 'Stop from the keyboard', page });
    // A bad radius is refused with a message naming it, and nothing starts.
    await page.selectOption('#steer-course', 'circle');
    await page.fill('#steer-radius', '500');
    await page.click('#steer-start');
    assert.match(await text(page, 'steer-error'), /radius/, 'the error names the radius');
    assert.equal(await mode(page), 'manual');
    console.log(`keyboard: pushes left and right; a point 12 cm to the right: heading ${h0}° -> ${h1}°; radius 500: "${await text(page, 'steer-error')}"`);
  });
});
