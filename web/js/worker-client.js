// Promises over web/worker.js (protocol in docs/web.md#worker-protocol): request ids, one pending map per
// worker, and cancellation by terminating the worker and starting a fresh one.

export class CancelledError extends Error {
  constructor() { super('cancelled'); this.name = 'CancelledError'; }
}

export class PlannerWorker {
  /** lazy: start the worker (and load the module) only on the first request or ensure(). */
  constructor(name, { url = 'worker.js', lazy = false } = {}) {
    this.name = name;
    this.url = url;
    this.nextId = 1;
    this.pending = new Map();
    this.worker = null;
    if (!lazy) this.start();
  }

  ensure() { if (!this.worker) this.start(); return this.ready; }

  start() {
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
    else p.reject(new Error(msg.error.message));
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

  /** Stops whatever runs now: every pending request rejects with CancelledError; a fresh worker starts. */
  cancel() {
    if (!this.worker) return;
    this.worker.terminate();
    this.failAll(new CancelledError());
    this.start();
  }
}
