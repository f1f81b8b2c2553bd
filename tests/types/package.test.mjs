// The JS package (dist/pkg) as a user gets it: packed with `npm pack`, installed from the tarball
// into a scratch folder with npm, imported under Node; its declarations in sync with what the wasm
// returns, with no `any` in them, and a typed example (example.ts, which uses the element's types
// too) type-checked with tsc --strict; the runnable example of docs/API.md run as it is written.
// Build first (./build.sh builds dist/); run with `node --test tests/types/`.

import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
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
  assert.deepEqual(files, ['README.md', 'package.json', 'quadturn.d.ts', 'quadturn.js', 'quadturn_bg.wasm', 'views.d.ts', 'views.js']);
  tarball = path.join(SCRATCH, info.filename);
  const pkg = JSON.parse(fs.readFileSync(path.join(PKG, 'package.json'), 'utf8'));
  assert.equal(pkg.type, 'module');
  assert.equal(pkg.types, './quadturn.d.ts');
  assert.deepEqual(Object.keys(pkg.exports), ['.', './views', './quadturn_bg.wasm', './package.json']);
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
