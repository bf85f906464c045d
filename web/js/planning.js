// Runs plans on a worker, newest first: a request made while another runs waits for it (only the newest waiting
// one is kept), unless the running one has been planning for longer than `patienceMs`: then it is cancelled —
// stopped in place where the worker shares a cancel flag, else by restarting the worker — and the newest request
// runs next. onStart(job) says when a job's plan begins in a ready worker (the module loaded), onDone(job,
// {result, ms}) / onFail(job, error) report.
import { CancelledError } from './worker-client.js';

export class PlanRunner {
  constructor(worker, { onDone, onFail, onBusy, onStart, patienceMs = 400 }) {
    this.worker = worker;
    this.onDone = onDone;
    this.onFail = onFail;
    this.onBusy = onBusy || (() => {});
    this.onStart = onStart || (() => {});
    this.patienceMs = patienceMs;
    this.current = null;
    this.next = null;
    this.cancelling = false;
  }

  get busy() { return !!this.current; }
  /** How long the running job has been planning: from when the worker was ready for it (0 before). */
  get runningFor() { return this.current && this.current.t0 ? performance.now() - this.current.t0 : 0; }

  submit(job) {
    this.next = job;
    if (!this.current) this.pump();
    else this.supersede();
  }

  /** A newer job waits: the running one is cancelled once it has had its patience (at once when it already has). */
  supersede() {
    if (!this.current || this.cancelling) return;
    clearTimeout(this.patienceTimer);
    const left = this.patienceMs - this.runningFor;
    if (this.current.t0 && left <= 0) { this.cancelling = true; this.worker.cancel(); return; }
    this.patienceTimer = setTimeout(() => { if (this.next) this.supersede(); }, Math.max(left, 20));
  }

  async pump() {
    const job = this.next;
    this.next = null;
    if (!job) { this.onBusy(false); return; }
    const current = { job, t0: 0 };
    this.current = current;
    this.cancelling = false;
    this.onBusy(true);
    try {
      const answer = this.worker.request(job.op, ...job.args);
      answer.catch(() => {}); // awaited below; a failure to load rejects both
      await this.worker.ready; // a fresh (or restarted) worker loads the module first: that is not planning time
      current.t0 = performance.now();
      this.onStart(job);
      if (this.next) this.supersede();
      const result = await answer;
      this.onDone(job, result, { stale: !!this.next });
    } catch (e) {
      if (!(e instanceof CancelledError) || !this.next) this.onFail(job, e);
    }
    clearTimeout(this.patienceTimer);
    this.current = null;
    this.pump();
  }

  /** The cancel button: drop what waits, stop what runs. */
  cancel() {
    this.next = null;
    clearTimeout(this.patienceTimer);
    if (this.current) this.worker.cancel();
  }
}
