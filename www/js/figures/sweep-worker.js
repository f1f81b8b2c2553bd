// A sweep worker: its own instance of the model, computing whole columns of a panel (cells that
// share propulsion and axial shift, so one warm-up each) and posting each column's results back.
// Messages in: {type: 'init', module?} (a compiled WebAssembly.Module, else the worker fetches
// the wasm itself), then {type: 'column', col, request} (the panel, see panelPlan). Out:
// {type: 'column', col, results, ms} or {type: 'error', col, message}; nothing thrown here is lost.

import init, { panelColumn } from '../../pkg/quadturn.js';

let ready = null;

function start(module) {
  ready = init(module ? { module_or_path: module } : undefined);
  ready.catch(() => {}); // reported with the first column that needs it
  return ready;
}

self.onmessage = async (e) => {
  const m = e.data;
  if (m.type === 'init') {
    start(m.module);
    return;
  }
  if (m.type !== 'column') return;
  try {
    await (ready ?? start());
    const t0 = performance.now();
    const results = panelColumn(m.request, m.col);
    self.postMessage({ type: 'column', col: m.col, results, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ type: 'error', col: m.col, message: String(err?.message ?? err) });
  }
};
