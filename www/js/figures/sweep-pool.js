// A pool of sweep workers (one per core, 2 to 8), each with its own model instance, handed
// columns in grid order so that a panel fills in from the left and no worker idles while columns
// remain. The wasm is compiled once here and passed to every worker. warm() starts the workers
// ahead of the first run (each instantiates the model and runs a throwaway column, see
// sweep-worker.js), and they serve run after run. Cancelling a run ends only the workers still
// computing it (a column cannot be interrupted) and starts warm replacements at once.

const WORKER_URL = new URL('./sweep-worker.js', import.meta.url);
const WASM_URL = new URL('../../pkg/quadturn_bg.wasm', import.meta.url);

export const POOL_SIZE = Math.min(8, Math.max(2, navigator.hardwareConcurrency || 2));

// Columns a worker holds at once: the next one waits in its queue while it posts a result, so
// that it never waits for the page to take that result and answer.
const QUEUE = 2;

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
    this.slots = []; // {worker, ready (a promise), warm, queued (columns given, not yet back)}
    this.job = null;
    this.jobs = 0;
    this.spawned = 0;
    this.starting = null;
    this.closed = false;
  }

  /**
   * Start the workers if need be; resolves when every one is warm (after a cancelled run, when
   * its replacements are). Rejects if a worker cannot start (the pool is then closed) or after
   * terminate().
   */
  warm() {
    if (this.closed) return Promise.reject(cancelled());
    this.starting ??= compiledModel().then((module) => {
      if (this.closed) throw cancelled();
      this.module = module;
      while (this.slots.length < this.size) this.slots.push(this.spawn());
    });
    return this.starting.then(() => Promise.all(this.slots.map((s) => s.ready)));
  }

  spawn() {
    const worker = new Worker(WORKER_URL, { type: 'module', name: `quadturn-sweep-${++this.spawned}` });
    const slot = { worker, warm: false, queued: 0 };
    slot.ready = new Promise((resolve, reject) => Object.assign(slot, { warmed: resolve, unwarmed: reject }));
    slot.ready.catch(() => {}); // warm() and run() report it
    worker.onmessage = (e) => this.onMessage(slot, e.data);
    worker.onerror = (e) => {
      e.preventDefault();
      this.fail(slot, new Error(`a sweep worker failed: ${e.message || 'its script or the model could not be loaded'}`));
    };
    worker.onmessageerror = () => this.fail(slot, new Error('a sweep worker sent a message that could not be read'));
    try {
      worker.postMessage({ type: 'init', module: this.module });
    } catch {
      worker.postMessage({ type: 'init' }); // this browser cannot pass a compiled module: the worker loads it
    }
    return slot;
  }

  /**
   * Compute the `count` columns of the panel `request` (see panelPlan); onColumn(index,
   * results, ms) as each arrives. Resolves when all are done; rejects with the first error (a
   * worker's message, with .col) or, after cancel() or terminate(), with an Error whose
   * .cancelled is true.
   */
  run(request, count, onColumn) {
    if (this.job) return Promise.reject(new Error('the pool is already running a sweep'));
    return new Promise((resolve, reject) => {
      const job = { id: ++this.jobs, request, count, onColumn, resolve, reject, next: 0, done: 0 };
      this.job = job;
      if (count === 0) this.finish(job);
      this.warm().catch((err) => this.end(job, err));
      // Each worker starts as soon as it is warm (those not warm yet start when they say so).
      this.starting?.then(() => this.slots.forEach((s) => this.feed(s)), () => {});
    });
  }

  feed(slot) {
    const j = this.job;
    if (!j || !slot.warm) return;
    // A second column only while there are more left than workers to share them.
    while (j.next < j.count && slot.queued < QUEUE && (slot.queued === 0 || j.count - j.next > this.slots.length)) {
      const col = j.next++;
      slot.queued++;
      slot.worker.postMessage({ type: 'column', job: j.id, col, request: j.request });
    }
  }

  onMessage(slot, m) {
    if (m.type === 'ready') {
      slot.warm = true;
      slot.warmed();
      this.feed(slot);
      return;
    }
    if (m.type === 'error' && m.job === undefined) {
      this.fail(slot, new Error(m.message)); // the model could not start in this worker
      return;
    }
    const j = this.job;
    if (!j || m.job !== j.id) return;
    if (m.type === 'error') {
      slot.queued--;
      this.end(j, Object.assign(new Error(m.message), { col: m.col }));
      return;
    }
    if (m.type !== 'column') return;
    slot.queued--;
    j.done++;
    this.feed(slot); // the worker first, then the page's handling of what it sent
    try {
      j.onColumn(m.col, m.results, m.ms);
    } catch (err) {
      this.end(j, err); // a failure of the page's own handling is shown like a worker's
      return;
    }
    if (j.done === j.count) this.finish(j);
  }

  finish(j) {
    if (this.job !== j) return;
    this.job = null;
    j.resolve();
  }

  /** End run `j` with `err`: the workers still computing its columns are replaced. */
  end(j, err) {
    if (this.job !== j) return;
    this.job = null;
    if (!this.closed) {
      this.slots = this.slots.map((s) => {
        if (!s.queued) return s;
        s.worker.terminate();
        return this.spawn();
      });
    }
    j.reject(err);
  }

  /** End the current run at once (what it was computing is lost); the pool stays usable. */
  cancel() {
    if (this.job) this.end(this.job, cancelled());
  }

  /** A worker that cannot work: the pool is closed, the run rejected with `err`. */
  fail(slot, err) {
    slot.unwarmed(err);
    const j = this.job;
    this.job = null;
    this.terminate();
    j?.reject(err);
  }

  /** End the workers at once (what they were computing is lost); the pool cannot be reused. */
  terminate() {
    this.closed = true;
    for (const s of this.slots) s.worker.terminate();
    this.slots = [];
    const j = this.job;
    this.job = null;
    j?.reject(cancelled());
  }
}
