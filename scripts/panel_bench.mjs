// A benchmark, not a test (`./build.sh bench` prints it): one 40 x 40 panel (lateral force,
// axial shift 1 cm, as tests/e2e's timing test) on the page's Figures screen in headless
// Chromium against the same grid natively (`quadturn sweep`, as many threads as the page has
// workers), interleaved, REPEATS times; medians and their ratios.
//
//   node scripts/panel_bench.mjs [DIST] [REPEATS]     (defaults: dist, 5)
//
// Per repeat: natively, the process's wall time and CPU time (user + system, from bash's
// `times`); in the browser, on a fresh page that has shown the Figures screen and waited for its
// pool to be warm (#screen-figures data-pool="ready", at most 10 s), the wall time from Compute
// to the last column's arrival on the main thread, the sum of the workers' own times for their
// columns (the `ms` each reports), and the CPU time of all of Chromium's processes over the same
// span (/proc), split into its workers' threads and the rest of the page. Skipped, saying why,
// without Chromium or playwright-core (tests/e2e, npm ci).

import { spawnSync, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { startServer, CHROMIUM_ARGS, SUB } from '../tests/e2e/helpers.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const DIST = path.resolve(process.argv[2] ?? path.join(ROOT, 'dist'));
const REPEATS = Number(process.argv[3] ?? 5);
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const BIN = process.env.QUADTURN_BIN || path.join(ROOT, 'target/release/quadturn');
const PANEL = { kind: 'lateral-force', resolution: 40, axialShift: 1 };
const CLI_GRID = ['--strategy', 'lateral-force', '--propulsion', '34:1350:40', '--intensity', '0:500:40', '--axial-shift', '1'];

const skip = (why) => {
  console.log(`panel benchmark skipped: ${why}`);
  process.exit(0);
};
if (!(Number.isInteger(REPEATS) && REPEATS >= 1)) {
  console.error(`invalid REPEATS = ${process.argv[3]}: valid range is a whole number from 1`);
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) skip(`no Chromium at ${CHROMIUM}`);
let chromium;
try {
  ({ chromium } = createRequire(path.join(ROOT, 'tests/e2e/package.json'))('playwright-core'));
} catch {
  skip('no playwright-core in tests/e2e/node_modules (cd tests/e2e && npm ci)');
}
for (const [what, file] of [['the page', path.join(DIST, 'index.html')], ['the CLI', BIN]]) {
  if (!fs.existsSync(file)) {
    console.error(`no ${what} at ${file}: ./build.sh build first`);
    process.exit(1);
  }
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

// ------------------------------------------------------------------ native

/** `quadturn sweep` of the grid on `threads` threads: {wall, cpu} in s. */
function native(threads) {
  const out = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'quadturn-bench-')), 'sweep.csv');
  // bash's `times` prints its own and then its children's user and system time.
  const script = '"$@" >/dev/null 2>&1 || exit 1; times';
  const t0 = performance.now();
  const r = spawnSync('bash', ['-c', script, 'bash', BIN, 'sweep', ...CLI_GRID, '--out', out], {
    encoding: 'utf8', env: { ...process.env, RAYON_NUM_THREADS: String(threads) },
  });
  const wall = (performance.now() - t0) / 1000;
  fs.rmSync(path.dirname(out), { recursive: true, force: true });
  if (r.status !== 0) throw new Error(`${BIN} sweep failed (exit ${r.status})`);
  const children = r.stdout.trim().split('\n').at(-1);
  const cpu = [...children.matchAll(/(\d+)m([\d.]+)s/g)].reduce((s, m) => s + Number(m[1]) * 60 + Number(m[2]), 0);
  return { wall, cpu };
}

// ------------------------------------------------------------------ browser

const TICK = Number(execFileSync('getconf', ['CLK_TCK'], { encoding: 'utf8' }).trim());

/** CPU time (s) of a /proc stat line: utime + stime, the fields after the command's ')'. */
function statCpu(stat) {
  const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  return { ppid: Number(f[1]), cpu: (Number(f[11]) + Number(f[12])) / TICK };
}

/** The CPU time (s) of the workers' threads (DedicatedWorker) of process `pid`. */
function workerThreadsCpu(pid) {
  let total = 0;
  for (const tid of fs.readdirSync(`/proc/${pid}/task`)) {
    const stat = fs.readFileSync(`/proc/${pid}/task/${tid}/stat`, 'utf8');
    if (stat.includes('(DedicatedWorker')) total += statCpu(stat).cpu;
  }
  return total;
}

/** CPU time (s) of the descendants of process `root` (Chromium's, under this one), from /proc:
 * {all, workers} (workers: their Web Workers' threads). */
function treeCpu(root) {
  const procs = new Map();
  for (const name of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    try {
      procs.set(Number(name), statCpu(fs.readFileSync(`/proc/${name}/stat`, 'utf8')));
    } catch {
      // a process that ended while we looked
    }
  }
  let all = 0;
  let workers = 0;
  const todo = [root];
  while (todo.length) {
    const pid = todo.pop();
    if (pid !== root) {
      all += procs.get(pid).cpu;
      try {
        workers += workerThreadsCpu(pid);
      } catch {
        // ended while we looked
      }
    }
    for (const [child, p] of procs) if (p.ppid === pid) todo.push(child);
  }
  return { all, workers };
}

// In the page before its scripts: the time of Compute (the form's submit) and of each column's
// arrival from a worker after it, with the worker's own `ms`.
function instrument() {
  const log = { submit: null, columns: [] };
  window.__panelBench = log;
  document.addEventListener('submit', () => {
    log.submit = performance.now();
    log.columns = [];
  }, true);
  const Native = window.Worker;
  window.Worker = class extends Native {
    constructor(...args) {
      super(...args);
      this.addEventListener('message', (e) => {
        if (log.submit !== null && e.data?.type === 'column') log.columns.push({ at: performance.now(), ms: e.data.ms });
      });
    }
  };
}

async function browserPanel(browser, base, pid) {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  try {
    const page = await context.newPage();
    await page.addInitScript(instrument);
    await page.goto(`${base}index.html?paused=1#figures`);
    await page.waitForFunction(() => document.body.dataset.ready === '1', null, { polling: 100, timeout: 30_000 });
    const warm = await page.waitForFunction(() => document.getElementById('screen-figures').dataset.pool === 'ready', null, { polling: 50, timeout: 10_000 })
      .then(() => true, () => false);
    const workers = await page.evaluate(() => Number(document.getElementById('screen-figures').dataset.workers) || null);
    await page.selectOption('#fig-kind', PANEL.kind);
    await page.selectOption('#fig-resolution', String(PANEL.resolution));
    await page.fill('#fig-axial-shift', String(PANEL.axialShift));
    const cpu0 = treeCpu(pid);
    await page.click('#fig-run');
    const status = await page.waitForFunction(() => {
      const s = document.getElementById('fig-status').textContent;
      return /^(done|error|failed|cancelled)/.test(s) && s;
    }, null, { polling: 20, timeout: 120_000 }).then((h) => h.jsonValue());
    const cpu1 = treeCpu(pid);
    const cpu = cpu1.all - cpu0.all;
    const workerCpu = cpu1.workers - cpu0.workers;
    if (!/^done/.test(status)) throw new Error(`the panel did not finish: ${status}`);
    const log = await page.evaluate(() => window.__panelBench);
    if (log.columns.length !== PANEL.resolution) throw new Error(`${log.columns.length} columns seen, not ${PANEL.resolution}`);
    const wall = (Math.max(...log.columns.map((c) => c.at)) - log.submit) / 1000;
    const workerSum = log.columns.reduce((s, c) => s + c.ms, 0) / 1000;
    const reported = Number(/in ([\d.]+) s \((\d+) workers\)/.exec(status)?.[2]);
    return { wall, workerSum, cpu, workerCpu, warm, workers: workers ?? reported };
  } finally {
    await context.close();
  }
}

// ------------------------------------------------------------------ run

const server = await startServer(DIST);
const base = `http://127.0.0.1:${server.address().port}${SUB}`;
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
const rows = [];
try {
  const pid = process.pid; // Chromium's processes are this one's children and theirs
  // A first page and a first native run, not counted: the disk cache, Chromium's start.
  const first = await browserPanel(browser, base, pid);
  native(first.workers);
  for (let i = 0; i < REPEATS; i++) {
    const n = native(first.workers);
    const b = await browserPanel(browser, base, pid);
    rows.push({ n, b });
    console.log(`  repeat ${i + 1}: native ${n.wall.toFixed(2)} s wall, ${n.cpu.toFixed(2)} s CPU; browser ${b.wall.toFixed(2)} s wall, `
      + `workers' columns ${b.workerSum.toFixed(2)} s, Chromium ${b.cpu.toFixed(2)} s CPU (its workers' threads ${b.workerCpu.toFixed(2)} s)`
      + `${b.warm ? '' : ' (the pool never said it was warm)'}`);
  }
} finally {
  await browser.close();
  server.closeAllConnections?.();
  server.close();
}

const m = (f) => median(rows.map(f));
const threads = rows[0].b.workers;
console.log(`40 x 40 panel (lateral force, axial shift 1 cm), ${threads} workers / threads, median of ${REPEATS}: `
  + `native ${m((r) => r.n.wall).toFixed(2)} s wall, ${m((r) => r.n.cpu).toFixed(2)} s CPU; `
  + `browser ${m((r) => r.b.wall).toFixed(2)} s wall from Compute to the last column, workers' columns ${m((r) => r.b.workerSum).toFixed(2)} s, `
  + `Chromium ${m((r) => r.b.cpu).toFixed(2)} s CPU, of which the workers' threads ${m((r) => r.b.workerCpu).toFixed(2)} s and the rest of the page `
  + `${m((r) => r.b.cpu - r.b.workerCpu).toFixed(2)} s`);
// Ratios per repeat (native and browser side by side under the same load), then their median.
console.log(`browser / native: wall ${m((r) => r.b.wall / r.n.wall).toFixed(2)}, workers' columns / native CPU ${m((r) => r.b.workerSum / r.n.cpu).toFixed(2)}, `
  + `Chromium CPU / native CPU ${m((r) => r.b.cpu / r.n.cpu).toFixed(2)} (the workers' threads alone ${m((r) => r.b.workerCpu / r.n.cpu).toFixed(2)})`);
