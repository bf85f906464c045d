// Promises over web/worker.js (protocol in docs/web.md#worker-protocol): request ids, one pending map per
// worker, and cancellation. A cross-origin isolated page (scripts/serve.mjs sends the headers) shares a flag with
// the worker (SharedArrayBuffer) that the planner polls as it polls its deadline: cancelling sets it and the
// running plan answers within milliseconds, in the same worker. Elsewhere the worker is terminated and a fresh one
// started (reloading the module).

export class CancelledError extends Error {
  constructor() { super('cancelled'); this.name = 'CancelledError'; }
}

/** An Int32Array over shared memory when the page may share memory with workers, else null. */
function sharedFlag() {
  if (!globalThis.crossOriginIsolated || typeof SharedArrayBuffer !== 'function') return null;
  return new Int32Array(new SharedArrayBuffer(4));
}

export class PlannerWorker {
  /** lazy: start the worker (and load the module) only on the first request or ensure(). */
  constructor(name, { url = 'worker.js', lazy = false } = {}) {
    this.name = name;
    this.url = url;
    this.nextId = 1;
    this.pending = new Map();
    this.worker = null;
    this.starts = 0; // how many workers were started (a restart after a cancel without the shared flag counts)
    // Requests with an id up to the flag's value are cancelled: one number, never reset, so a cancel can never
    // reach a request sent after it.
    this.cancelFlag = sharedFlag();
    if (!lazy) this.start();
  }

  /** Whether cancel() stops a running plan in place (the shared flag) rather than by restarting the worker. */
  get stopsInPlace() { return !!this.cancelFlag; }

  ensure() { if (!this.worker) this.start(); return this.ready; }

  start() {
    this.starts++;
    this.worker = new Worker(this.url, { name: `quadsteer-${this.name}` });
    this.ready = new Promise((resolve, reject) => {
      this.resolveReady = resolve;
      this.rejectReady = reject;
    });
    this.ready.catch(() => {});
    this.worker.onmessage = (e) => this.receive(e.data);
    this.worker.onerror = (e) => {
      e.preventDefault();
      const err = new Error(`planner worker error: ${e.message || 'failed to start'}`);
      this.rejectReady(err);
      this.failAll(err);
    };
    if (this.cancelFlag) this.worker.postMessage({ type: 'cancel-flag', flag: this.cancelFlag });
  }

  receive(msg) {
    if (msg.type === 'ready') return this.resolveReady(msg.version);
    if (msg.type === 'fatal') {
      const err = new Error(`the planner module failed to load: ${msg.message}`);
      this.rejectReady(err);
      return this.failAll(err);
    }
    const p = this.pending.get(msg.id);
    if (!p) return;
    this.pending.delete(msg.id);
    if (msg.ok) p.resolve({ result: msg.result, ms: msg.ms, world: msg.world });
    else p.reject(msg.cancelled ? new CancelledError() : new Error(msg.error.message));
  }

  failAll(err) {
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
  }

  get busy() { return this.pending.size > 0; }

  /** Sends one request; resolves with {result, ms, world} (ms: time spent in the worker; world: for plans, whether
   *  the worker 'built' a world for it or 'reused' the one kept from the plan before). */
  request(op, ...args) {
    this.ensure();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, op, args });
    });
  }

  /** The result only. */
  async call(op, ...args) { return (await this.request(op, ...args)).result; }

  /**
   * Stops whatever runs or waits now: every pending request rejects with CancelledError. With the shared flag the
   * worker and its kept world stay (the plans answer "cancelled" at their next check); otherwise a fresh worker
   * starts.
   */
  cancel() {
    if (!this.worker) return;
    if (this.cancelFlag) {
      Atomics.store(this.cancelFlag, 0, this.nextId - 1);
      return;
    }
    this.worker.terminate();
    this.failAll(new CancelledError());
    this.start();
  }
}
