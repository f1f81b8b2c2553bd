// A pool of sweep workers (one per core, 2 to 8), each with its own model instance, handed one
// column at a time in grid order so that a panel fills in from the left and no worker idles
// while columns remain. The wasm is compiled once here and passed to every worker.

const WORKER_URL = new URL('./sweep-worker.js', import.meta.url);
const WASM_URL = new URL('../../pkg/quadturn_bg.wasm', import.meta.url);

export const POOL_SIZE = Math.min(8, Math.max(2, navigator.hardwareConcurrency || 2));

let compiled = null;

/** The model compiled once for all workers; null if that fails (each worker then loads it). */
function compiledModel() {
  compiled ??= fetch(WASM_URL)
    .then((r) => {
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      return r.arrayBuffer();
    })
    .then((bytes) => WebAssembly.compile(bytes))
    .catch(() => {
      compiled = null;
      return null;
    });
  return compiled;
}

function cancelled() {
  return Object.assign(new Error('cancelled'), { cancelled: true });
}

export class SweepPool {
  constructor(size = POOL_SIZE) {
    this.size = size;
    this.workers = [];
    this.job = null;
    this.closed = false;
  }

  async start() {
    if (this.workers.length) return;
    const module = await compiledModel();
    if (this.closed) throw cancelled();
    for (let i = 0; i < this.size; i++) {
      const w = new Worker(WORKER_URL, { type: 'module', name: `quadturn-sweep-${i + 1}` });
      w.onmessage = (e) => this.onMessage(w, e.data);
      w.onerror = (e) => {
        e.preventDefault();
        this.fail(new Error(`a sweep worker failed: ${e.message || 'its script or the model could not be loaded'}`));
      };
      w.onmessageerror = () => this.fail(new Error('a sweep worker sent a message that could not be read'));
      try {
        w.postMessage({ type: 'init', module });
      } catch {
        w.postMessage({ type: 'init' }); // this browser cannot pass a compiled module: the worker loads it
      }
      this.workers.push(w);
    }
  }

  /**
   * Compute the `count` columns of the panel `request` (see panelPlan); onColumn(index,
   * results, ms) as each arrives. Resolves when all are done; rejects with the first error (a
   * worker's message, with .col) or, after terminate(), with an Error whose .cancelled is true.
   */
  async run(request, count, onColumn) {
    if (this.job) throw new Error('the pool is already running a sweep');
    await this.start();
    return new Promise((resolve, reject) => {
      this.job = { request, count, onColumn, resolve, reject, next: 0, busy: new Set() };
      for (const w of this.workers) this.feed(w);
    });
  }

  feed(w) {
    const j = this.job;
    if (!j) return;
    if (j.next < j.count) {
      const col = j.next++;
      j.busy.add(w);
      w.postMessage({ type: 'column', col, request: j.request });
    } else if (j.busy.size === 0) {
      this.job = null;
      j.resolve();
    }
  }

  onMessage(w, m) {
    const j = this.job;
    if (!j) return;
    if (m.type === 'error') {
      this.fail(Object.assign(new Error(m.message), { col: m.col }));
      return;
    }
    if (m.type !== 'column') return;
    j.busy.delete(w);
    try {
      j.onColumn(m.col, m.results, m.ms);
    } catch (err) {
      this.fail(err); // a failure of the page's own handling is shown like a worker's
      return;
    }
    if (this.job === j) this.feed(w);
  }

  /** Stop everything and reject the current run with `err`. */
  fail(err) {
    const j = this.job;
    this.job = null;
    this.terminate();
    j?.reject(err);
  }

  /** End the workers at once (what they were computing is lost); the pool cannot be reused. */
  terminate() {
    this.closed = true;
    for (const w of this.workers) w.terminate();
    this.workers = [];
    const j = this.job;
    this.job = null;
    j?.reject(cancelled());
  }
}
