// The JS package (dist/pkg) as a user gets it: packed with `npm pack`, installed from the tarball
// into a scratch folder with npm, imported under Node; its declarations in sync with what the wasm
// returns, with no `any` in them, and a typed example (example.ts, which uses the element's types
// too) type-checked with tsc --strict; the runnable example of docs/API.md run as it is written.
// Build first (./build.sh builds dist/); run with `node --test tests/types/`.

import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import ts from 'typescript';
import { collect, samplesFile } from './samples.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, '../..');
const DIST = path.resolve(process.env.QUADTURN_DIST || path.join(ROOT, 'dist'));
const PKG = path.join(DIST, 'pkg');
const SCRATCH = path.join(ROOT, 'target', 'package-test');
const TSC = path.join(HERE, 'node_modules', 'typescript', 'bin', 'tsc');
const version = /^version = "([^"]+)"/m.exec(fs.readFileSync(path.join(ROOT, 'Cargo.toml'), 'utf8'))[1];

const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
let tarball;

before(() => {
  assert.ok(fs.existsSync(path.join(PKG, 'package.json')), `no package in ${PKG}: build it first (./build.sh)`);
  fs.rmSync(SCRATCH, { recursive: true, force: true });
  fs.mkdirSync(SCRATCH, { recursive: true });
});

test('npm pack makes a tarball of the package, with its files and nothing else', () => {
  const [info] = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', SCRATCH], PKG));
  assert.equal(info.name, 'quadturn');
  assert.equal(info.version, version, 'the version is the crate\'s');
  assert.equal(info.filename, `quadturn-${version}.tgz`);
  const files = info.files.map((f) => f.path).sort();
  const element = files.filter((f) => f.startsWith('element/'));
  assert.deepEqual(files.filter((f) => !f.startsWith('element/')), ['README.md', 'package.json', 'quadturn.d.ts', 'quadturn.js', 'quadturn_bg.wasm', 'views.d.ts', 'views.js']);
  // The element with its modules, stylesheets and declarations, and no copy of the wasm.
  for (const f of ['element/quadturn-sim.js', 'element/quadturn-sim.d.ts', 'element/quadturn-sim.css', 'element/play-area.css', 'element/js/play/play-area.js', 'element/js/i18n/locales/de.js', 'element/js/i18n/locales/zh-CN.js', 'element/pkg/quadturn.js', 'element/pkg/quadturn.d.ts']) {
    assert.ok(element.includes(f), `${f} in the package`);
  }
  assert.ok(!element.some((f) => f.endsWith('.wasm')), 'one wasm module, at the package root');
  tarball = path.join(SCRATCH, info.filename);
  const pkg = JSON.parse(fs.readFileSync(path.join(PKG, 'package.json'), 'utf8'));
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './quadturn.d.ts');
  assert.deepEqual(Object.keys(pkg.exports), ['.', './views', './element', './element/quadturn-sim.css', './element/play-area.css', './quadturn_bg.wasm', './package.json']);
  // The element defines itself when imported: a bundler must keep that import.
  assert.deepEqual(pkg.sideEffects, ['./element/quadturn-sim.js']);
  assert.ok(!pkg.dependencies, 'no dependencies: it installs offline');
  console.log(`package: ${info.filename} ${fs.statSync(tarball).size} bytes packed, ${info.unpackedSize} unpacked (wasm ${fs.statSync(path.join(PKG, 'quadturn_bg.wasm')).size} bytes)`);
});

test('the tarball installs with npm into a scratch folder and runs the protocol under Node', () => {
  fs.writeFileSync(path.join(SCRATCH, 'package.json'), JSON.stringify({ name: 'scratch', private: true, type: 'module' }, null, 2));
  run('npm', ['install', '--no-audit', '--no-fund', '--offline', `./${path.basename(tarball)}`], SCRATCH);
  assert.ok(fs.existsSync(path.join(SCRATCH, 'node_modules/quadturn/quadturn_bg.wasm')));
  fs.writeFileSync(path.join(SCRATCH, 'run.mjs'), `
import { readFile } from 'node:fs/promises';
import init, { runProtocol, Simulation, frameLayout } from 'quadturn';
import { StateViews } from 'quadturn/views';
const { memory } = await init({ module_or_path: await readFile(new URL(import.meta.resolve('quadturn/quadturn_bg.wasm'))) });
const outcome = runProtocol({ propulsion: 330, 'lateral-force': 100, 'axial-shift': 1 });
const sim = new Simulation({ propulsion: 330 });
sim.advance(1);
const layout = frameLayout();
const x = new StateViews(memory, layout).frame(sim)[layout.x];
sim.free();
console.log(JSON.stringify({ outcome, x }));
`);
  const { outcome, x } = JSON.parse(run('node', ['run.mjs'], SCRATCH));
  // The native run, bit for bit (the fixture is `quadturn run --json` of the same parameters).
  const fixture = JSON.parse(fs.readFileSync(path.join(ROOT, 'tests/fixtures/standard_run.json'), 'utf8'));
  assert.equal(outcome.stable, true);
  assert.equal(outcome.curvature, fixture.curvature);
  assert.equal(outcome.strideFrequency, fixture.stride_frequency);
  assert.deepEqual(outcome.dutyFactors, fixture.duty_factors);
  assert.equal(outcome.params.controls['lateral-force'], 100);
  assert.ok(x > 5, `walked forward in a second: x = ${x}`);
});

test('every relative import of the package resolves to a file in it', () => {
  const root = path.join(SCRATCH, 'node_modules/quadturn');
  const walk = (dir) => fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(path.join(dir, e.name)) : [path.join(dir, e.name)]));
  const modules = walk(root).filter((f) => /\.(m?js|d\.ts)$/.test(f));
  const broken = [];
  for (const file of modules) {
    const text = fs.readFileSync(file, 'utf8');
    for (const m of text.matchAll(/(?:from|import)\s*['"](\.{1,2}\/[^'"]+)['"]/g)) {
      let target = path.resolve(path.dirname(file), m[1]);
      if (file.endsWith('.d.ts') && target.endsWith('.js')) target = target.replace(/\.js$/, '.d.ts');
      if (!target.startsWith(root + path.sep) || !fs.existsSync(target)) broken.push(`${path.relative(root, file)}: ${m[1]}`);
    }
  }
  assert.deepEqual(broken, []);
  assert.ok(modules.length > 20, `${modules.length} modules`);
});

test('a Node-only project type-checks against the package (lib without "dom")', () => {
  const dir = path.join(SCRATCH, 'node-only');
  fs.mkdirSync(dir, { recursive: true });
  fs.symlinkSync(path.join(SCRATCH, 'node_modules'), path.join(dir, 'node_modules'), 'dir');
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'node-only', private: true, type: 'module' }));
  fs.writeFileSync(path.join(dir, 'run.ts'), `
import init, { runProtocol, Simulation, frameLayout, type Outcome } from 'quadturn';
import { StateViews } from 'quadturn/views';
declare const wasm: Uint8Array;
export async function main(): Promise<number> {
  const { memory } = await init({ module_or_path: wasm });
  const o: Outcome = runProtocol({ propulsion: 330 });
  const sim = new Simulation({ propulsion: 330 });
  const x = new StateViews(memory, frameLayout()).frame(sim)[frameLayout().x];
  sim.free();
  return (o.curvature ?? 0) + x + memory.buffer.byteLength;
}
`);
  fs.writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({
    compilerOptions: { strict: true, noEmit: true, target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', lib: ['ES2022', 'ESNext.Disposable'], types: [], skipLibCheck: false },
    files: ['run.ts'],
  }));
  let output = '';
  try {
    run('node', [TSC, '-p', 'tsconfig.json', '--pretty', 'false'], dir);
  } catch (e) {
    output = `${e.stdout}${e.stderr}`;
  }
  assert.equal(output, '', `tsc in a project without the dom lib:\n${output}`);
});

test('the JS API refuses text for a control, says when a Simulation was freed, and gives duty factors by limb', async () => {
  const Q = await import(pathToFileURL(path.join(SCRATCH, 'node_modules/quadturn/quadturn.js')));
  await Q.default({ module_or_path: fs.readFileSync(path.join(SCRATCH, 'node_modules/quadturn/quadturn_bg.wasm')) });
  const sim = new Q.Simulation({ propulsion: 330 });
  assert.throws(() => sim.setControl('bending', '0.3'), { message: "invalid bending = '0.3': valid range is a number in [-2, 2] rad" });
  assert.throws(() => sim.setControl('bending', 'abc'), { message: "invalid bending = 'abc': valid range is a number in [-2, 2] rad" });
  sim.setControl('bending', 0.3);
  for (let k = 0; k < 5; k++) sim.advance(1);
  const limbs = ['LF', 'RF', 'LH', 'RH'];
  const readout = sim.readout();
  assert.deepEqual(Object.keys(readout.dutyFactors), limbs);
  assert.deepEqual(Object.keys(Q.runProtocol({ propulsion: 330 }).dutyFactors), limbs);
  const plan = Q.panelPlan({ kind: 'bending', n: 2, axialShift: 1 });
  const [cell] = Q.panelColumn({ kind: 'bending', n: 2, axialShift: 1 }, 0);
  for (const key of ['dutyFactors', 'strideFrequencies', 'strides']) assert.deepEqual(Object.keys(cell[key]), limbs, key);
  assert.match(plan.identity.grid, /^kind=bending propulsion=\S+ intensity=0,2 axial-shift=1$/);
  sim.free();
  assert.throws(() => sim.time(), { message: 'Simulation.time(): this Simulation was freed (free() was called on it); make a new one with new Simulation(params)' });
  assert.throws(() => sim.setControl('bending', 0.1), /^Error: Simulation\.setControl\(\): this Simulation was freed/);
  sim.free();
});

test('<quadturn-sim> imported from the installed package runs in a browser, with its stylesheets', async () => {
  const { chromium } = await import('playwright-core');
  const site = path.join(SCRATCH, 'browser');
  fs.mkdirSync(site, { recursive: true });
  // A page as a bundler-less site writes it: the element's module from node_modules, by path.
  fs.writeFileSync(path.join(site, 'index.html'), `<!doctype html><meta charset="utf-8">
<script type="module">import '/node_modules/quadturn/element/quadturn-sim.js';</script>
<quadturn-sim propulsion="330" bending="0.3" controls="bending"></quadturn-sim>`);
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm' };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1').pathname;
    const file = url.startsWith('/node_modules/') ? path.join(SCRATCH, url) : path.join(site, url === '/' ? 'index.html' : url);
    if (!fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': types[path.extname(file)] ?? 'application/octet-stream' }).end(fs.readFileSync(file));
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'] });
  try {
    const page = await browser.newPage();
    const missing = [];
    page.on('response', (r) => { if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) missing.push(r.url()); });
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    const state = await page.evaluate(async () => {
      const el = document.querySelector('quadturn-sim');
      await customElements.whenDefined('quadturn-sim');
      await el.ready;
      const sheets = [...el.shadowRoot.querySelectorAll('link[rel=stylesheet]')].map((l) => Boolean(l.sheet));
      await new Promise((resolve) => el.addEventListener('quadturn-readout', resolve, { once: true }));
      return { sheets, time: el.simulation.time(), height: el.getBoundingClientRect().height };
    });
    assert.deepEqual(missing, []);
    assert.deepEqual(errors, []);
    assert.deepEqual(state.sheets, [true, true], 'both stylesheets loaded');
    assert.ok(state.time > 0 && state.height > 100, JSON.stringify(state));
  } finally {
    await browser.close();
    await new Promise((resolve) => server.close(resolve));
  }
});

test('docs/API.md: its runnable example runs as written against the installed package', () => {
  const doc = fs.readFileSync(path.join(ROOT, 'docs/API.md'), 'utf8');
  const m = /<!-- runnable: node -->\s*```js\n([\s\S]*?)```/.exec(doc);
  assert.ok(m, 'docs/API.md has a block marked <!-- runnable: node -->');
  fs.writeFileSync(path.join(SCRATCH, 'api-example.mjs'), m[1]);
  const printed = run('node', ['api-example.mjs'], SCRATCH);
  const expected = /<!-- prints -->\s*```text\n([\s\S]*?)```/.exec(doc);
  assert.ok(expected, 'docs/API.md says what it prints');
  // Line for line, with the numbers masked: a change of the model's defaults changes them, and
  // must not fail this test; a line more or less, or other words, do.
  const mask = (text) => text.trim().split('\n').map((l) => l.replace(/-?\d+(\.\d+)?/g, '#'));
  assert.deepEqual(mask(printed), mask(expected[1]), `the example prints what docs/API.md says; it printed:\n${printed}`);
});

/** Every `any` in a declaration file (as TypeScript parses it: words in comments do not count). */
function anys(file) {
  const src = ts.createSourceFile(file, fs.readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, true);
  const found = [];
  const walk = (node) => {
    if (node.kind === ts.SyntaxKind.AnyKeyword) {
      const { line } = src.getLineAndCharacterOfPosition(node.getStart());
      found.push(`${path.relative(DIST, file)}:${line + 1}: ${node.parent.getText().slice(0, 100)}`);
    }
    ts.forEachChild(node, walk);
  };
  walk(src);
  return found;
}

test('no `any` in the declarations of the package and the element', () => {
  const files = [path.join(PKG, 'quadturn.d.ts'), path.join(PKG, 'views.d.ts'), path.join(DIST, 'quadturn-sim.d.ts')];
  assert.deepEqual(files.flatMap(anys), []);
});

test('the declarations match what every export returns, and type-check the typed example (tsc --strict)', async () => {
  // The installed package, as the example imports it.
  const Q = await import(pathToFileURL(path.join(SCRATCH, 'node_modules/quadturn/quadturn.js')));
  const views = await import(pathToFileURL(path.join(SCRATCH, 'node_modules/quadturn/views.js')));
  const { memory } = await Q.default({ module_or_path: fs.readFileSync(path.join(SCRATCH, 'node_modules/quadturn/quadturn_bg.wasm')) });
  const { samples, called } = collect(Q, views, memory);

  // Every export and every method is called (a new one fails here until samples.mjs calls it).
  const exported = Object.keys(Q).filter((k) => typeof Q[k] === 'function' && !['default', 'initSync', 'Simulation'].includes(k));
  const methods = Object.getOwnPropertyNames(Q.Simulation.prototype).filter((k) => !k.startsWith('__')).map((k) => `Simulation.${k}`);
  const viewExports = Object.keys(views).map((k) => `views.${k}`);
  const missing = [...exported, ...methods, ...viewExports].filter((k) => !called.has(k));
  assert.deepEqual(missing, [], 'exports the sync test does not call (add them to tests/types/samples.mjs)');

  // The samples and the example, checked together against the installed declarations and the
  // element's (dist/quadturn-sim.d.ts with the package's beside it, as a static host serves them).
  fs.writeFileSync(path.join(SCRATCH, 'samples.ts'), samplesFile(samples));
  fs.copyFileSync(path.join(HERE, 'example.ts'), path.join(SCRATCH, 'example.ts'));
  fs.mkdirSync(path.join(SCRATCH, 'site/pkg'), { recursive: true });
  fs.copyFileSync(path.join(DIST, 'quadturn-sim.d.ts'), path.join(SCRATCH, 'site/quadturn-sim.d.ts'));
  for (const f of ['quadturn.d.ts', 'views.d.ts']) fs.copyFileSync(path.join(PKG, f), path.join(SCRATCH, 'site/pkg', f));
  fs.writeFileSync(path.join(SCRATCH, 'tsconfig.json'), JSON.stringify({
    compilerOptions: {
      strict: true, noEmit: true, target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext',
      // ESNext.Disposable: wasm-bindgen declares Simulation[Symbol.dispose] (docs/API.md).
      lib: ['ES2022', 'ESNext.Disposable', 'DOM', 'DOM.Iterable'], types: [], skipLibCheck: false, noUnusedLocals: true,
    },
    files: ['samples.ts', 'example.ts'],
  }, null, 2));
  let output = '';
  try {
    run('node', [TSC, '--noEmit', '--strict', '-p', 'tsconfig.json', '--pretty', 'false'], SCRATCH);
  } catch (e) {
    output = `${e.stdout}${e.stderr}`;
  }
  assert.equal(output, '', `tsc found errors (a field the wasm returns that src/wasm/types.d.ts does not declare, or the other way round; samples in ${path.relative(ROOT, SCRATCH)}/samples.ts):\n${output}`);
  console.log(`declarations: ${samples.length} returned values and inputs of ${called.size} exports and methods type-checked, and the example`);
});
