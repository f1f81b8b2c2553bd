// Screenshots of the page at the sizes it is made for, and its fit measurements, for looking at
// what was built (not a test: `node --test` runs only *.test.mjs).
//
//   node tests/e2e/screenshots.mjs [out-dir]      (default: test-artifacts/screens)
//
// Serves QUADTURN_DIST (default <repo>/dist) on 127.0.0.1, drives /usr/bin/chromium, and for
// each viewport and screen writes a PNG and prints document scrollHeight against innerHeight and
// where the canvas, the sliders, the time controls and the measures are. With DOCS=1 it also
// writes the README's pictures into docs/ at 1366 x 768. LOCALE=de (or es, fr, zh-CN) takes
// them in that language (the files are named with it); ONLY=projector-1024 keeps the viewports
// whose name has it; FIGURE=1 computes a 10 x 10 panel on the Figures screen first. TOUR=1
// takes every step of the Tour after "Show me" (and the full sweep's detail open, where the
// locale shows it) at 1024x768 (also in projector mode), 1366x768 and on an 820x1180 tablet,
// with the panel's fit.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer, CHROMIUM_ARGS, fitReport, fastForward, installClock } from './helpers.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '../..');
const DIST = path.resolve(process.env.QUADTURN_DIST || path.join(ROOT, 'dist'));
const OUT = path.resolve(process.argv[2] || path.join(ROOT, 'test-artifacts', 'screens'));

const VIEWPORTS = [
  { name: 'projector-1024x768', width: 1024, height: 768 },
  { name: 'laptop-1366x768', width: 1366, height: 768 },
  { name: 'desktop-1920x1080', width: 1920, height: 1080 },
  { name: 'tablet-820x1180', width: 820, height: 1180, touch: true },
  { name: 'phone-390x844', width: 390, height: 844, touch: true },
];
const SCREENS = ['walk', 'steer', 'figures', 'tour'];

fs.mkdirSync(OUT, { recursive: true });
const server = await startServer(DIST, { embedHost: true });
const base = `http://127.0.0.1:${server.address().port}/sub/path/`;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: CHROMIUM_ARGS });

async function open(vp, query = '', { clock = false } = {}) {
  const context = await browser.newContext({ viewport: { width: vp.width, height: vp.height }, hasTouch: Boolean(vp.touch), isMobile: Boolean(vp.touch) });
  const page = await context.newPage();
  page.on('pageerror', (e) => console.log(`pageerror: ${e.message}`));
  if (clock) await installClock(page);
  const locale = process.env.LOCALE;
  const withLocale = locale ? (query.startsWith('?') ? `?locale=${locale}&${query.slice(1)}` : `?locale=${locale}${query}`) : query;
  await page.goto(`${base}index.html${withLocale}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { polling: 100 });
  return { page, context };
}

/** The README's pictures, at 1366 x 768 (a laptop, and the projector's common width). */
async function docs() {
  const vp = { width: 1366, height: 768 };
  const DOCS = path.join(ROOT, 'docs');
  {
    const { page, context } = await open(vp, '?speed=4', { clock: true });
    await page.selectOption('#preset', 'lateral-force-medium');
    await fastForward(page, 12);
    await page.screenshot({ path: path.join(DOCS, 'visualizer.png') });
    await context.close();
  }
  {
    // The pilot on a figure eight at about 6 cm/s (200 dyn): the model with the best
    // configuration, a ghost with the paper's speed bands.
    const { page, context } = await open(vp, '?speed=4&propulsion=200#steer', { clock: true });
    await fastForward(page, 4);
    await page.selectOption('#steer-course', 'eight');
    await page.selectOption('#steer-policy', 'best');
    await page.click('#steer-start');
    await page.click('#st-ghost');
    await page.selectOption('#ghost-policy', 'paper');
    await page.click('#ghost-start');
    await page.click('#view-toggle');
    await page.uncheck('#follow');
    await page.click('#view-toggle');
    for (let k = 0; k < 60 && !/^Goal reached/.test(await page.$eval('#steer-announce', (e) => e.textContent)); k++) await fastForward(page, 2);
    await fastForward(page, 1);
    await page.click('#st-goal');
    await page.evaluate(() => window.__frames(1, 16));
    await page.screenshot({ path: path.join(DOCS, 'steering-view.png') });
    console.log(`steering-view: ${await page.$eval('#steer-announce', (e) => e.textContent)} / ghost: ${await page.$eval('#ghost-status', (e) => e.textContent)}`);
    await context.close();
  }
  {
    const { page, context } = await open(vp, '?paused=1#figures');
    await page.selectOption('#fig-kind', 'bending');
    await page.selectOption('#fig-resolution', '40');
    await page.fill('#fig-axial-shift', '1');
    await page.click('#fig-run');
    await page.waitForFunction(() => /^done/.test(document.getElementById('fig-status').textContent), null, { polling: 250, timeout: 120_000 });
    const box = await page.$eval('#fig-heatmap', (c) => {
      const r = c.getBoundingClientRect();
      const [x, y, w, h] = c.dataset.plot.split(' ').map(Number);
      return { x: r.left + x, y: r.top + y, w, h };
    });
    await page.mouse.move(box.x + box.w * 0.07, box.y + box.h * 0.78);
    await page.waitForTimeout(300);
    await page.screenshot({ path: path.join(DOCS, 'figures-view.png') });
    console.log(`figures-view: ${await page.$eval('#fig-status', (e) => e.textContent)}`);
    await context.close();
  }
  {
    // The body-size control: the same kind of panel on a cat-sized body, in its own units.
    const { page, context } = await open(vp, '?paused=1#figures');
    await page.selectOption('#fig-kind', 'lateral-force');
    await page.selectOption('#fig-body', 'cat');
    await page.selectOption('#fig-resolution', '40');
    await page.click('#fig-run');
    await page.waitForFunction(() => /^done/.test(document.getElementById('fig-status').textContent), null, { polling: 250, timeout: 300_000 });
    await page.screenshot({ path: path.join(DOCS, 'figures-cat.png') });
    console.log(`figures-cat: ${await page.$eval('#fig-status', (e) => e.textContent)}`);
    await context.close();
  }
}

/** The states a person meets: menus open, an info box, a fall, locked sliders, the tablet's touch. */
async function states() {
  const vp = { width: 1366, height: 768 };
  const shot = async (page, name) => page.screenshot({ path: path.join(OUT, `state-${name}.png`) });
  {
    const { page, context } = await open(vp, '?speed=4', { clock: true });
    await page.selectOption('#preset', 'bending-slow');
    await fastForward(page, 14);
    await page.click('#view-toggle');
    await shot(page, 'view-and-key');
    await page.click('#view-toggle');
    await page.click('#more-toggle');
    await shot(page, 'more-measures');
    await page.click('#more-toggle');
    await page.click('#ctl-bending-about');
    await shot(page, 'info');
    await page.keyboard.press('Escape');
    await page.click('#contrast');
    await page.click('#view-toggle');
    await shot(page, 'projector-key');
    await context.close();
  }
  {
    const { page, context } = await open(vp, '?speed=4&propulsion=330&bending=1.5', { clock: true });
    for (let k = 0; k < 10 && !(await page.isVisible('#failure')); k++) await fastForward(page, 2);
    await shot(page, 'fall');
    await context.close();
  }
  {
    const { page, context } = await open({ width: 1024, height: 768 }, '?speed=4&projector=1#steer', { clock: true });
    await fastForward(page, 3);
    await page.selectOption('#steer-course', 'corner');
    await page.click('#steer-start');
    await fastForward(page, 4);
    await page.click('#tab-walk');
    await fastForward(page, 0.2);
    await shot(page, 'locked-1024-projector');
    await context.close();
  }
  {
    const { page, context } = await open({ width: 1366, height: 768 }, '#tour', { clock: true });
    await page.click('#tour-next');
    await page.click('#tour-show');
    await fastForward(page, 10);
    await shot(page, 'tour');
    await context.close();
  }
}

/** Each step of the Tour after "Show me", and its sweep detail, at the sizes it must fit. */
async function tourSteps() {
  const sizes = VIEWPORTS.filter((v) => ['projector-1024x768', 'laptop-1366x768', 'tablet-820x1180'].includes(v.name));
  for (const vp of [...sizes, { ...sizes[0], name: `${sizes[0].name}-projector`, projector: true }]) {
    const { page, context } = await open(vp, `${vp.projector ? '?projector=1' : ''}#tour`, { clock: true });
    const steps = await page.$eval('#tour-count', (e) => Number(/(\d+)\D*$/.exec(e.textContent)[1]));
    for (let i = 1; i <= steps; i++) {
      await page.click('#tour-show');
      await fastForward(page, 3);
      const panel = await page.$eval('#screen-tour', (e) => ({ bottom: Math.round(e.getBoundingClientRect().bottom), scrolls: e.scrollHeight > e.clientHeight + 1 }));
      const name = `${process.env.LOCALE ? `${process.env.LOCALE}-` : ''}tour-${vp.name}-step${i}`;
      await page.screenshot({ path: path.join(OUT, `${name}.png`) });
      const r = await fitReport(page);
      const sweep = await page.$$eval('#tour-sweep', (l) => (l[0] && !l[0].hidden ? l[0].querySelector('p').textContent : ''));
      console.log(`${name}: "${sweep}"; page ${r.scrollWidth}x${r.scrollHeight} in ${r.innerWidth}x${r.innerHeight}; panel bottom ${panel.bottom}${panel.scrolls ? ', panel scrolls' : ''}`);
      if (await page.isVisible('#tour-sweep-about')) {
        await page.click('#tour-sweep-about');
        await page.screenshot({ path: path.join(OUT, `${name}-detail.png`) });
        await page.keyboard.press('Escape');
      }
      if (i < steps) await page.click('#tour-next');
    }
    await context.close();
  }
}

try {
  if (process.env.TOUR) await tourSteps();
  if (process.env.DOCS) await docs();
  if (process.env.STATES) await states();
  // TOUR=1 takes the Tour's pictures only.
  for (const vp of VIEWPORTS.filter((v) => !process.env.TOUR && (!process.env.ONLY || v.name.includes(process.env.ONLY)))) {
    for (const projector of [false, true]) {
      if (projector && vp.touch) continue;
      for (const screen of SCREENS) {
        const { page, context } = await open(vp, `${projector ? '?projector=1' : ''}#${screen}`, { clock: true });
        if (screen === 'figures' && process.env.FIGURE) {
          await page.selectOption('#fig-resolution', '10');
          await page.click('#fig-run');
          await page.waitForFunction(() => !document.getElementById('fig-run').disabled && document.getElementById('fig-cancel').disabled && document.getElementById('fig-caption').textContent, null, { polling: 250, timeout: 120_000 });
          await page.focus('#fig-heatmap');
        }
        if (screen !== 'figures') {
          await page.evaluate(() => {
            const p = document.getElementById('preset');
            p.value = 'lateral-force-medium';
            p.dispatchEvent(new Event('change'));
          });
          await fastForward(page, 12);
        }
        const r = await fitReport(page);
        const name = `${process.env.LOCALE ? `${process.env.LOCALE}-` : ''}${vp.name}${projector ? '-projector' : ''}-${screen}`;
        await page.screenshot({ path: path.join(OUT, `${name}.png`) });
        console.log(`${name}: ${JSON.stringify(r)}`);
        await context.close();
      }
    }
  }
  // The embed in a 640 x 400 iframe on a plain page.
  if (!process.env.TOUR) {
    const { page, context } = await open({ width: 900, height: 600 }, '');
    await page.goto(`http://127.0.0.1:${server.address().port}/embed-host.html?src=${encodeURIComponent('sub/path/index.html?embed=1&controls=bending,propulsion&speed=2')}`);
    const frame = await (await page.waitForSelector('iframe')).contentFrame();
    await frame.waitForFunction(() => document.body.dataset.ready === '1');
    await page.waitForTimeout(3000);
    const r = await frame.evaluate(() => ({ scrollHeight: document.documentElement.scrollHeight, innerHeight, scrollWidth: document.documentElement.scrollWidth, innerWidth }));
    await page.screenshot({ path: path.join(OUT, 'embed-640x400.png') });
    console.log(`embed-640x400: ${JSON.stringify(r)}`);
    await context.close();
  }
} finally {
  await browser.close();
  server.close();
}
