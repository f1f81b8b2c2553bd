// What the browser tests and the screenshot script share: the static server (the page under a
// sub-path, and a plain host page for the embed's iframe), Chromium's flags, a controllable
// animation clock, and the fit measurements.

import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

export const SUB = '/sub/path/';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.map': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.woff2': 'font/woff2',
};

const escapeHtml = (s) => s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** A plain HTML page, as a companion site would have it, with the README's iframe snippet. */
export function embedHostPage(src, width = 640, height = 400) {
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Companion page</title></head>
<body>
<h1>A page that embeds the model</h1>
<iframe src="${escapeHtml(src)}" width="${width}" height="${height}" title="quadturn: a model mouse turning"></iframe>
</body></html>`;
}

/**
 * Serve `dir` under SUB on 127.0.0.1 (a random port). Only the sub-path is served, so a page
 * that asks for /pkg/... instead of a relative URL gets a 404; with `embedHost`, also
 * /embed-host.html?src=...&w=...&h=..., a plain page with that iframe.
 */
export function startServer(dir, { embedHost = false } = {}) {
  const server = http.createServer((req, res) => {
    const send = (status, body, type = 'text/plain; charset=utf-8') => {
      res.writeHead(status, { 'Content-Type': type, 'Cache-Control': 'no-store' });
      res.end(req.method === 'HEAD' ? undefined : body);
    };
    if (req.method !== 'GET' && req.method !== 'HEAD') return send(405, 'method not allowed');
    let url;
    let pathname;
    try {
      url = new URL(req.url, 'http://127.0.0.1');
      pathname = decodeURIComponent(url.pathname);
    } catch {
      return send(400, 'bad url');
    }
    if (embedHost && pathname === '/embed-host.html') {
      const q = url.searchParams;
      return send(200, embedHostPage(q.get('src') ?? '', Number(q.get('w') ?? 640), Number(q.get('h') ?? 400)), MIME['.html']);
    }
    if (pathname === SUB.slice(0, -1)) {
      res.writeHead(301, { Location: SUB });
      return res.end();
    }
    if (!pathname.startsWith(SUB)) return send(404, 'not found');
    let file = path.resolve(dir, '.' + path.posix.sep + pathname.slice(SUB.length));
    if (file !== dir && !file.startsWith(dir + path.sep)) return send(403, 'forbidden');
    fs.stat(file, (err, st) => {
      if (!err && st.isDirectory()) file = path.join(file, 'index.html');
      fs.readFile(file, (err2, data) => {
        if (err2) return send(404, 'not found');
        send(200, data, MIME[path.extname(file).toLowerCase()] || 'application/octet-stream');
      });
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

/**
 * Replace the page's animation frames with a clock the test drives (before the page loads):
 * window.__frames(n, ms) runs n frames, each `ms` later than the last. Simulated time then
 * depends on the frames given, not on how busy the machine is.
 */
export async function installClock(page) {
  await page.addInitScript(() => {
    const queue = [];
    let now = 0;
    let id = 0;
    window.requestAnimationFrame = (cb) => {
      queue.push(cb);
      return ++id;
    };
    window.cancelAnimationFrame = () => {};
    window.__frames = (n, ms) => {
      for (let i = 0; i < n; i++) {
        now += ms;
        for (const cb of queue.splice(0)) cb(now);
      }
      return now;
    };
  });
}

/** Run `seconds` of simulated time at the page's speed setting, in 0.1-s frames (the loop's
 * longest), then one short frame to draw; then let the page's readout (every 100 ms) catch up. */
export async function fastForward(page, seconds, { chunk = 2 } = {}) {
  const speed = Number(await page.$eval('#speed', (s) => s.value));
  let left = seconds;
  while (left > 1e-9) {
    const s = Math.min(chunk, left);
    await page.evaluate((n) => window.__frames(n, 100), Math.ceil(s / (0.1 * speed) - 1e-9));
    left -= s;
    await page.waitForTimeout(120); // a readout in between, as a person would see it
  }
  await page.evaluate(() => window.__frames(1, 16));
  await page.waitForTimeout(250);
}

/** How the page fits: document size against the window, and where the key parts are. */
export function fitReport(page) {
  return page.evaluate(() => {
    const vw = innerWidth;
    const vh = innerHeight;
    const box = (el) => {
      if (!el) return null;
      const r = el.getBoundingClientRect();
      const inside = r.width > 0 && r.height > 0 && r.left >= -0.5 && r.top >= -0.5 && r.right <= vw + 0.5 && r.bottom <= vh + 0.5;
      return { x: Math.round(r.left), y: Math.round(r.top), w: Math.round(r.width), h: Math.round(r.height), inside };
    };
    const visible = (el) => el && el.getClientRects().length > 0;
    const sliders = [...document.querySelectorAll('.slider')].filter(visible).map((s) => s.querySelector('input[type="range"]'));
    const sliderBoxes = sliders.map(box);
    return {
      scrollHeight: document.documentElement.scrollHeight,
      innerHeight: vh,
      scrollWidth: document.documentElement.scrollWidth,
      innerWidth: vw,
      rootFont: getComputedStyle(document.documentElement).fontSize,
      canvas: visible(document.getElementById('view')) ? box(document.getElementById('view')) : null,
      time: visible(document.querySelector('.pa-time')) ? box(document.querySelector('.pa-time')) : null,
      speed: visible(document.getElementById('out-speed')) ? box(document.getElementById('out-speed')) : null,
      curvature: visible(document.getElementById('out-curvature')) ? box(document.getElementById('out-curvature')) : null,
      radius: visible(document.getElementById('out-radius')) ? box(document.getElementById('out-radius')) : null,
      sliders: sliderBoxes.length,
      slidersInside: sliderBoxes.filter((b) => b?.inside).length,
      lastSliderBottom: sliderBoxes.length ? Math.max(...sliderBoxes.map((b) => b.y + b.h)) : null,
    };
  });
}
