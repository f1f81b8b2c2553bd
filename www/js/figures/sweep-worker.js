// A sweep worker: its own instance of the model, computing whole columns of a panel (cells that
// share propulsion and axial shift, so one warm-up each) and posting each column's results back.
// Messages in: {type: 'init', module?} (a compiled WebAssembly.Module, else the worker fetches
// the wasm itself), then {type: 'column', job, col, request} (the panel, see panelPlan). Out:
// {type: 'ready'} once the model is instantiated and warm, {type: 'column', job, col, results,
// ms} or {type: 'error', job?, col?, message} (without a job: the model could not start);
// nothing thrown here is lost.

import init, { panelColumn } from '../../pkg/quadturn.js';

// The throwaway column run at start: two cells at the panels' highest propulsion (a few tens of
// ms), enough for the engine to compile the model's hot code optimised before the first real
// column, which would otherwise run much of its length on the baseline compiler's code.
const WARM_UP = { request: { kind: 'lateral-force', n: 2, axialShift: 0 }, col: 1 };

const message = (err) => String(err?.message ?? err);

let ready = null;

async function start(module) {
  await init(module ? { module_or_path: module } : undefined);
  panelColumn(WARM_UP.request, WARM_UP.col);
}

self.onmessage = async (e) => {
  const m = e.data;
  if (m.type === 'init') {
    ready = start(m.module);
    try {
      await ready;
      self.postMessage({ type: 'ready' });
    } catch (err) {
      self.postMessage({ type: 'error', message: message(err) });
    }
    return;
  }
  if (m.type !== 'column') return;
  try {
    await ready;
    const t0 = performance.now();
    const results = panelColumn(m.request, m.col);
    self.postMessage({ type: 'column', job: m.job, col: m.col, results, ms: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ type: 'error', job: m.job, col: m.col, message: message(err) });
  }
};
