// The JS package's last steps, run by build.sh on wasm-bindgen's output in DIST/pkg:
//
// 1. Declarations a Node-only project type-checks: wasm-bindgen's quadturn.d.ts names web
//    platform types (RequestInfo, Response, URL, BufferSource, WebAssembly.*) that exist only
//    with TypeScript's `dom` lib. Each becomes an alias that is the platform's own type where the
//    project has it and a stand-in where it does not.
// 2. A clear error after free(): wasm-bindgen's methods on a freed Simulation fail with "null
//    pointer passed to rust"; guard.js, appended to quadturn.js, names the method and says why.
// 3. The <quadturn-sim> element as `quadturn/element`: www/quadturn-sim.js, the modules it
//    imports (found by following its imports, so the set follows the element, with the
//    string tables js/i18n loads by locale), its stylesheets and declarations, in pkg/element/
//    with www's layout; its imports of the page's pkg/ (quadturn.js, views.js) land on two-line
//    re-exports of the package's own modules, so that a page importing both `quadturn` and
//    `quadturn/element` loads one wasm module.
//
//   node www/package/finish.mjs DIST

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const WWW = path.resolve(HERE, '..');
const DIST = path.resolve(process.argv[2] ?? 'dist');
const PKG = path.join(DIST, 'pkg');

function fail(message) {
  console.error(`finish.mjs: ${message}`);
  process.exit(1);
}

// 1. Platform types.
const PLATFORM = `
// The web platform's types the init functions name: the platform's own where this project has
// them (TypeScript's "dom" lib, or a runtime's declarations), stand-ins where it does not, so
// that these declarations also type-check in a Node-only project (lib without "dom").
type Platform = typeof globalThis;
type PlatformClass<K extends string, Otherwise> = Platform extends { [key in K]: { prototype: infer T } } ? T : Otherwise;
type WasmNamespace = Platform extends { WebAssembly: infer W } ? W : {};
type WasmClass<K extends string, Otherwise> = WasmNamespace extends { [key in K]: { prototype: infer T } } ? T : Otherwise;
/** \`WebAssembly.Module\`. */
export type WasmModule = WasmClass<'Module', object>;
/** \`WebAssembly.Memory\`: the module's memory, whose \`buffer\` the views read. */
export type WasmMemory = WasmClass<'Memory', { readonly buffer: ArrayBuffer; grow(delta: number): number }>;
/** \`WebAssembly.Table\`. */
export type WasmTable = WasmClass<'Table', object>;
/** \`Request\`, \`Response\` and \`URL\` (never, where the project has no fetch). */
export type FetchRequest = PlatformClass<'Request', never>;
export type FetchResponse = PlatformClass<'Response', never>;
export type WebURL = PlatformClass<'URL', never>;
/** \`BufferSource\`. */
export type Bytes = ArrayBuffer | ArrayBufferView;
`;

const dtsPath = path.join(PKG, 'quadturn.d.ts');
let dts = fs.readFileSync(dtsPath, 'utf8');
if (dts.includes('type Platform = typeof globalThis;')) fail(`${PKG} is finished already: run wasm-bindgen again first (./build.sh)`);
const code = (text) => text.split('\n').map((line) => (/^\s*(\*|\/\/|\/\*)/.test(line) ? line : line.replace(/\b(RequestInfo|Response|URL|BufferSource)\b|\bWebAssembly\.(Module|Memory|Table)\b/g, (_, web, wasm) => {
  if (wasm) return `Wasm${wasm}`;
  return { RequestInfo: 'FetchRequest | string', Response: 'FetchResponse', URL: 'WebURL', BufferSource: 'Bytes' }[web];
}))).join('\n');
dts = code(dts) + PLATFORM;
const left = dts.split('\n').filter((l) => !/^\s*(\*|\/\/|\/\*)/.test(l) && /\b(RequestInfo|BufferSource)\b|\bWebAssembly\./.test(l));
if (left.length) fail(`quadturn.d.ts still names platform types:\n${left.join('\n')}`);
fs.writeFileSync(dtsPath, dts);
const views = fs.readFileSync(path.join(PKG, 'views.d.ts'), 'utf8');
if (/\bWebAssembly\./.test(views.replace(/\/\/.*|\/\*[\s\S]*?\*\//g, ''))) fail('views.d.ts names WebAssembly: use the WasmMemory of quadturn.d.ts');

// 2. The guard against use after free().
const jsPath = path.join(PKG, 'quadturn.js');
const js = fs.readFileSync(jsPath, 'utf8');
if (!/^export class Simulation\b/m.test(js) || !js.includes('this.__wbg_ptr = 0')) fail('quadturn.js: no Simulation class freed through __wbg_ptr (wasm-bindgen changed?)');
fs.writeFileSync(jsPath, `${js}\n${fs.readFileSync(path.join(HERE, 'guard.js'), 'utf8')}`);

// 3. The element.
const ELEMENT = path.join(PKG, 'element');
const importsOf = (file) => [...fs.readFileSync(file, 'utf8').matchAll(/^\s*(?:import|export)\s[^'";]*?from\s*['"](\.{1,2}\/[^'"]+)['"]|^\s*import\s*['"](\.{1,2}\/[^'"]+)['"]/gm)].map((m) => m[1] ?? m[2]);
const seen = new Set();
const queue = [path.join(WWW, 'quadturn-sim.js')];
const shims = new Set();
while (queue.length) {
  const file = queue.pop();
  if (seen.has(file)) continue;
  seen.add(file);
  for (const spec of importsOf(file)) {
    const target = path.resolve(path.dirname(file), spec);
    const rel = path.relative(WWW, target);
    if (rel.startsWith('..')) fail(`${path.relative(WWW, file)} imports ${spec}, outside www/`);
    if (rel.startsWith(`pkg${path.sep}`)) shims.add(rel);
    else queue.push(target);
  }
}
// A module that loads one of a directory's modules by name (js/i18n loads its string tables by
// locale: import(`./locales/${code}.js`)) takes that directory's modules along.
const dynamicDirs = (file) => [...fs.readFileSync(file, 'utf8').matchAll(/import\(`(\.{1,2}\/[^`$]*\/)\$\{[^}]+\}\.js`\)/g)].map((m) => path.resolve(path.dirname(file), m[1]));
for (const file of [...seen]) {
  for (const dir of dynamicDirs(file)) {
    for (const name of fs.readdirSync(dir)) if (name.endsWith('.js')) seen.add(path.join(dir, name));
  }
}
fs.rmSync(ELEMENT, { recursive: true, force: true });
const copy = (rel) => {
  fs.mkdirSync(path.dirname(path.join(ELEMENT, rel)), { recursive: true });
  fs.copyFileSync(path.join(WWW, rel), path.join(ELEMENT, rel));
};
for (const file of seen) copy(path.relative(WWW, file));
for (const rel of ['quadturn-sim.d.ts', 'quadturn-sim.css', 'play-area.css']) copy(rel);
for (const rel of shims) {
  const name = path.basename(rel);
  if (!['quadturn.js', 'views.js'].includes(name)) fail(`the element imports pkg/${name}, which the package does not have`);
  const up = path.relative(path.dirname(path.join(ELEMENT, rel)), PKG).split(path.sep).join('/');
  const dir = path.dirname(path.join(ELEMENT, rel));
  fs.mkdirSync(dir, { recursive: true });
  const base = name.replace(/\.js$/, '');
  const reexport = `// The package's own ${name}, where the element's page layout looks for it.\nexport * from '${up}/${name}';\n`;
  const withDefault = name === 'quadturn.js' ? `${reexport}export { default } from '${up}/${name}';\n` : reexport;
  fs.writeFileSync(path.join(dir, name), withDefault);
  fs.writeFileSync(path.join(dir, `${base}.d.ts`), withDefault);
}
// The element's declarations import the package's; their page layout has them in pkg/ too.
if (!shims.has(path.join('pkg', 'quadturn.js'))) fail('the element does not import pkg/quadturn.js');
console.log(`finish.mjs: declarations for Node and the web, the free() guard, the element (${seen.size} modules)`);
