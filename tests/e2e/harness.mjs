// The browser tests' harness: one static server and one Chromium for the whole run (registered
// with node:test's before/after when first imported), pages with their errors, off-site
// requests and CSP violations collected, and the waits and readings the tests share.

import { before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer, SUB, CHROMIUM_ARGS, installClock } from './helpers.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
export const ROOT = path.resolve(HERE, '../..');
export const DIST = path.resolve(process.env.QUADTURN_DIST || path.join(ROOT, 'dist'));
export const ARTIFACTS = path.join(ROOT, 'test-artifacts');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
export const WAIT = 30_000; // the longest any single page-level wait may take
export const TEST_TIMEOUT = 90_000;
export const LAPTOP = { width: 1366, height: 768 };

// ---------------------------------------------------------------- shared state

let server;
export let browser;
export let origin; // http://127.0.0.1:PORT
export let base; // origin + SUB
let notReadyCount = 0; // loads that never became ready

before(async () => {
  assert.ok(
    fs.existsSync(path.join(DIST, 'index.html')),
    `no index.html in ${DIST}: build the page first or set QUADTURN_DIST`,
  );
  assert.ok(fs.existsSync(CHROMIUM), `no Chromium at ${CHROMIUM} (apt-get install chromium)`);
  server = await startServer(DIST, { embedHost: true });
  origin = `http://127.0.0.1:${server.address().port}`;
  base = origin + SUB;
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: CHROMIUM_ARGS,
  });
});

after(async () => {
  try {
    if (browser) await browser.close();
  } finally {
    if (server) {
      server.closeAllConnections?.();
      await new Promise((resolve) => server.close(resolve));
    }
  }
});

// ---------------------------------------------------------------- helpers

export const isFavicon = (url) => {
  try {
    return new URL(url).pathname.endsWith('/favicon.ico');
  } catch {
    return false;
  }
};

/**
 * Open a fresh context + page at SUB/index.html + query (which may end in a #screen) and wait
 * for data-ready="1". Options: viewport (default 1366 x 768, a laptop), touch (hasTouch, a
 * mobile viewport), clock (animation frames driven by the test, see helpers.mjs installClock).
 * Returns { page, context, errors, requests, offsite, csp, close }. `errors` collects console
 * errors, page errors, failed requests and responses >= 400 (favicon 404 excepted); `offsite`
 * collects requests to anywhere but the test server (they are aborted, never sent); `csp` the
 * page's Content-Security-Policy violations (read with cspViolations(page)).
 */
export async function loadPage(query = '', { waitReady = true, viewport = LAPTOP, touch = false, clock = false, path: file = 'index.html', locale } = {}) {
  // `locale`: the browser's language (navigator.languages), as a class's machine has it.
  const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch, ...(locale ? { locale } : {}) });
  const errors = [];
  const requests = [];
  const offsite = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith(origin + '/')) return route.continue();
    offsite.push(url);
    return route.abort('blockedbyclient');
  });
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective}: ${e.blockedURI || e.sample || '?'}`));
  });
  if (clock) await installClock(page);
  page.on('console', (msg) => {
    if (msg.type() !== 'error') return;
    if (isFavicon(msg.location()?.url ?? '') && /404|Failed to load resource/.test(msg.text())) return;
    errors.push(`console.error: ${msg.text()} (${msg.location()?.url ?? '?'})`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.stack || err.message || err}`));
  page.on('request', (req) => requests.push(req.url()));
  page.on('requestfailed', (req) => {
    if (isFavicon(req.url())) return;
    if (offsite.includes(req.url())) return; // reported through `offsite`
    errors.push(`requestfailed: ${req.url()} (${req.failure()?.errorText})`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400 && !isFavicon(res.url())) {
      errors.push(`HTTP ${res.status()}: ${res.url()}`);
    }
  });
  const close = () => context.close().catch(() => {});
  try {
    await page.goto(`${base}${file}${query}`, { waitUntil: 'load', timeout: WAIT });
    if (waitReady) {
      // Bound the cost of a page that never starts: after two such loads, later ones wait 5 s.
      const timeout = notReadyCount >= 2 ? 5000 : WAIT;
      // An uncaught exception before ready ends the wait early (after a 2-s grace period).
      const ready = () => page.evaluate(() => document.body?.dataset.ready === '1');
      const end = Date.now() + timeout;
      let firstError = 0;
      while (!(await ready())) {
        if (!firstError && errors.some((e) => e.startsWith('pageerror'))) firstError = Date.now();
        if (Date.now() > end || (firstError && Date.now() - firstError > 2000)) {
          notReadyCount++;
          throw new Error(
            `page never set data-ready="1" (waited ${Date.now() - (end - timeout)} ms)\n` +
              [...errors, ...offsite.map((u) => `off-site request: ${u}`)].join('\n'),
          );
        }
        await sleep(100);
      }
    }
  } catch (e) {
    await close();
    throw e;
  }
  return { page, context, errors, requests, offsite, close };
}

/** The CSP violations the page has seen so far. */
export const cspViolations = (page) => page.evaluate(() => window.__csp ?? []);

/** Open a page, run fn({page, ...}), always close it; fails on uncaught page errors, off-site
 * requests and CSP violations. */
export async function withPage(query, fn, options = {}) {
  const p = await loadPage(query, options);
  try {
    await fn(p);
    const uncaught = p.errors.filter((e) => e.startsWith('pageerror'));
    assert.deepEqual(uncaught, [], 'uncaught exceptions in the page');
    assert.deepEqual(p.offsite, [], 'requests to hosts other than the test server');
    assert.deepEqual(await cspViolations(p.page), [], 'Content-Security-Policy violations');
  } finally {
    await p.close();
  }
}

export const text = (page, id) => page.$eval(`#${id}`, (el) => el.textContent.trim());

/** The More measures' words for who steers (www/js/controls/labels.js MODE_WORDS) and for the
 * start-up once over (STAGE_WORDS), and the readout's mode they stand for. */
const MODES = { 'the sliders': 'manual', 'a goal': 'goal', 'a sequence': 'schedule' };
export const STARTED = 'over';

/** Who steers the model, as the readout's mode: manual, goal or schedule (from #out-mode). */
export const mode = async (page) => {
  const shown = await text(page, 'out-mode');
  return MODES[shown] ?? shown;
};

/** parseFloat of an element's text (unicode minus accepted); NaN for "–" and the like. */
export async function readNumber(page, id) {
  return parseFloat((await text(page, id)).replace(/\u2212/g, '-'));
}

export const value = (page, id) => page.$eval(`#${id}`, (el) => el.value);

/** Everything the page shows that is useful when a wait times out. */
export async function snapshot(page) {
  return page
    .evaluate(() => {
      const o = {};
      for (const el of document.querySelectorAll('output[id]')) o[el.id] = el.textContent.trim();
      const f = document.getElementById('failure');
      o.failure = f && !f.hidden ? f.textContent.trim().replace(/\s+/g, ' ') : null;
      return o;
    })
    .catch((e) => ({ snapshotError: String(e) }));
}

export async function failureText(page) {
  return page.evaluate(() => {
    const f = document.getElementById('failure');
    return f && !f.hidden && f.offsetParent !== null ? f.textContent.trim().replace(/\s+/g, ' ') : null;
  });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/**
 * Poll predicate() (async ok) until it returns a truthy value, which is returned. On timeout
 * throws with `label`, the last value and (with `page`) a snapshot of the readouts. With
 * `page`, also fails at once when the model falls (#failure shown).
 */
export async function waitFor(predicate, timeout = WAIT, { label = 'condition', page, interval = 200 } = {}) {
  const end = Date.now() + timeout;
  let last;
  for (;;) {
    last = await predicate();
    if (last) return last;
    if (page) {
      const fell = await failureText(page);
      if (fell) throw new Error(`model fell while waiting for ${label}: ${fell}\n${JSON.stringify(await snapshot(page))}`);
    }
    if (Date.now() > end) {
      const snap = page ? `\npage: ${JSON.stringify(await snapshot(page))}` : '';
      throw new Error(`timed out after ${timeout} ms waiting for ${label}; last value ${JSON.stringify(last)}${snap}`);
    }
    await sleep(interval);
  }
}

/** Wait until readout `id` is a number and its last `n` readings (every `interval` ms) agree within `tol`. */
export async function readSettled(page, id, { n = 4, tol = 0.05, interval = 750, timeout = WAIT } = {}) {
  const seen = [];
  return waitFor(
    async () => {
      const v = await readNumber(page, id);
      if (!Number.isFinite(v)) {
        seen.length = 0;
        return false;
      }
      seen.push(v);
      if (seen.length < n) {
        await sleep(interval);
        return false;
      }
      const last = seen.slice(-n);
      const lo = Math.min(...last);
      const hi = Math.max(...last);
      if (hi - lo <= tol * Math.max(Math.abs(hi), Math.abs(lo), 1e-9)) return { v: last[n - 1] };
      await sleep(interval);
      return false;
    },
    timeout,
    { label: `#${id} to settle`, page, interval: 0 },
  ).then((r) => r.v);
}

/** Set a range input the way a user would, firing input and change. */
export async function setSlider(page, id, v) {
  await page.$eval(
    `#${id}`,
    (el, v) => {
      el.value = String(v);
      el.dispatchEvent(new Event('input', { bubbles: true }));
      el.dispatchEvent(new Event('change', { bubbles: true }));
    },
    v,
  );
  assert.equal(Number(await value(page, id)), v, `#${id} did not take the value ${v}`);
}

/**
 * Wait for a numeric readout to satisfy ok(v); returns v. With `stage`, #out-stage must read
 * that too (STARTED: the start-up is over).
 */
export const waitReadout = (page, id, ok, label, { timeout = WAIT, stage } = {}) =>
  waitFor(
    async () => {
      if (stage && (await text(page, 'out-stage')) !== stage) return false;
      const v = await readNumber(page, id);
      return Number.isFinite(v) && ok(v) ? { v } : false;
    },
    timeout,
    { label: `#${id} ${label}`, page, interval: 250 },
  ).then((r) => r.v);

/** Pixel statistics of a 2-D canvas: size, distinct colours, share not of the commonest colour, hash. */
export function canvasStats(page, id) {
  return page.$eval(`#${id}`, (c) => {
    const ctx = c.getContext('2d');
    if (!ctx || !c.width || !c.height) return { width: c.width, height: c.height, noContext: !ctx };
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const counts = new Map();
    let hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      const k = ((d[i] << 24) | (d[i + 1] << 16) | (d[i + 2] << 8) | d[i + 3]) >>> 0;
      counts.set(k, (counts.get(k) || 0) + 1);
      hash = (Math.imul(hash, 31) + k) | 0;
    }
    const total = d.length / 4;
    const top = Math.max(...counts.values());
    return { width: c.width, height: c.height, distinct: counts.size, nonBackground: (total - top) / total, hash };
  });
}

export const EXPECT_NO_FAILURE = async (page) => assert.equal(await failureText(page), null, 'the model fell');


export { fastForward, fitReport } from './helpers.mjs';

/** Go to a screen with its tab, as a person would. */
export async function goScreen(page, id) {
  await page.click(`#tab-${id}`);
  await waitFor(() => page.evaluate((id) => document.body.dataset.screen === id, id), 5000, { label: `the ${id} screen` });
}

/** The link "Copy link" writes (the address bar's, then). */
export async function copyLink(page) {
  await page.click('#copy-link');
  await waitFor(async () => (await text(page, 'link-message')) !== '', 5000, { label: 'Copy link to say so' });
  return page.url();
}
