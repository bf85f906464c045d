// Runs plans on a worker, newest first: a request made while another runs waits for it (only the newest waiting
// one is kept), unless the running one has taken longer than `patienceMs`, in which case the worker is restarted
// and the newest request runs at once. onDone(job, {result, ms}) / onFail(job, error) report.
import { CancelledError } from './worker-client.js';

export class PlanRunner {
  constructor(worker, { onDone, onFail, onBusy, patienceMs = 400 }) {
    this.worker = worker;
    this.onDone = onDone;
    this.onFail = onFail;
    this.onBusy = onBusy || (() => {});
    this.patienceMs = patienceMs;
    this.current = null;
    this.next = null;
  }

  get busy() { return !!this.current; }
  get runningFor() { return this.current ? performance.now() - this.current.t0 : 0; }

  submit(job) {
    this.next = job;
    if (!this.current) this.pump();
    else if (this.runningFor > this.patienceMs) this.worker.cancel();
  }

  async pump() {
    const job = this.next;
    this.next = null;
    if (!job) { this.onBusy(false); return; }
    this.current = { job, t0: performance.now() };
    this.onBusy(true);
    try {
      const answer = await this.worker.request(job.op, ...job.args);
      this.onDone(job, answer, { stale: !!this.next });
    } catch (e) {
      if (!(e instanceof CancelledError) || !this.next) this.onFail(job, e);
    }
    this.current = null;
    this.pump();
  }

  /** The cancel button: drop what waits, stop what runs. */
  cancel() {
    this.next = null;
    if (this.current) this.worker.cancel();
  }
}
