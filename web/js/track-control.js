// The Track controls beside the player (the toggle, the noise select, the seed field with its message) and the
// tracking runs they ask the multi-modal worker for: once the plan shown has arrived, the worker's `track` op
// re-plans it in its kept world and drives it with the simulated robot (planner.track, milliseconds), so the plan is
// drawn first and the page never waits for the run. Only the newest request waits while one runs (planning.js's
// PlanRunner, never cancelling a run for a newer one: the worker's plans go first). A run belongs to the plan of one
// generation; app.tracking holds the one shown ({state: 'done', job, run, timeline}) until the next run of that plan
// arrives, and is dropped with it. A seed the page refuses stands with its message and is never sent; the one in
// force stays (app.ui.seed).
import { PlanRunner } from './planning.js';
import { checkSeed, trackedTimeline } from './tracking.js';
import { CancelledError } from './worker-client.js';

export class TrackControl {
  /**
   * app: the page's state (app.ui.track / noise / seed, app.tracking); worker: the multi-modal PlannerWorker;
   * els: {toggle, options (the noise and seed, shown while Track is on), noise, seed, message}; planShown() → the multi-modal plan shown ({result, job}) or null;
   * changed(): what is shown of the tracking changed; uiChanged(): a setting changed (the URL hash).
   */
  constructor(app, worker, els, { planShown, changed, uiChanged }) {
    this.app = app;
    this.els = els;
    this.planShown = planShown;
    this.changed = changed;
    this.uiChanged = uiChanged;
    this.pending = null;  // the newest job asked for and not yet answered
    this.error = null;    // {job, message}: the module refused the newest job
    this.runner = new PlanRunner(worker, { onDone: (j, a) => this.done(j, a), onFail: (j, e) => this.failed(j, e),
      patienceMs: Infinity });
    app.tracking = null;
    els.toggle.addEventListener('change', () => this.setOn(els.toggle.checked));
    els.noise.addEventListener('change', () => { app.ui.noise = els.noise.value; this.uiChanged(); this.request(); });
    els.seed.addEventListener('change', () => this.commitSeed());
    els.seed.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); this.commitSeed(); } });
    // a refusal goes as soon as the field holds a valid seed again (applied on Enter or leaving the field)
    els.seed.addEventListener('input', () => { if (checkSeed(els.seed.value).ok) this.showSeedMessage(''); });
    this.sync();
  }

  /** The controls from app.ui (a link, the start). A seed that is not valid stands in the field with its message. */
  sync(seedText) {
    const { ui } = this.app;
    this.els.toggle.checked = !!ui.track;
    this.els.options.hidden = !ui.track;
    this.els.noise.value = ui.noise;
    this.els.seed.value = seedText ?? String(ui.seed);
    const check = checkSeed(this.els.seed.value);
    this.showSeedMessage(check.ok ? '' : check.message);
  }

  /** app.ui was set (the toggle, a link): off drops everything Track added, on asks for the plan shown's run. */
  applied() {
    if (!this.app.ui.track) {
      this.runner.next = null;
      this.pending = null;
      this.error = null;
      this.app.tracking = null;  // the run, the robot, its path, the error plot, the card's table
    }
    this.changed();
    this.request();
  }

  setOn(on) {
    this.app.ui.track = on;
    this.els.toggle.checked = on;
    this.els.options.hidden = !on;
    this.uiChanged();
    this.applied();
  }

  commitSeed() {
    const check = checkSeed(this.els.seed.value);
    if (!check.ok) { this.showSeedMessage(check.message); return; }
    this.showSeedMessage('');
    if (check.value === this.app.ui.seed) return;
    this.app.ui.seed = check.value;
    this.uiChanged();
    this.request();
  }

  showSeedMessage(text) {
    this.els.message.textContent = text;
    this.els.seed.classList.toggle('invalid', !!text);
    this.els.seed.setAttribute('aria-invalid', text ? 'true' : 'false');
  }

  /** The options a run is asked for: the seed in force and the noise level. */
  options() { return { seed: this.app.ui.seed, noise: this.app.ui.noise }; }

  /** Asks for the run of the plan shown with the options in force, unless it is shown or asked for already. */
  request() {
    const plan = this.planShown();
    if (!this.app.ui.track || !plan || !plan.result.success) return;
    const tracking = this.options();
    const key = JSON.stringify([plan.job.gen, tracking]);
    const shown = this.app.tracking;
    if ((shown && shown.key === key) || (this.pending && this.pending.key === key)) return;
    const { text, overrides } = plan.job.args[0];
    this.pending = { key, gen: plan.job.gen, world: plan.job.world, op: 'track', args: [{ text, overrides, tracking }] };
    this.error = null;
    this.runner.submit(this.pending);
    this.changed();
  }

  /**
   * A new plan arrived: the run of the plan before is not this one's. Stale (a newer plan waits, as while dragging):
   * its run is not asked for, so that the worker goes on to the newer plan.
   */
  planArrived(stale = false) {
    const plan = this.planShown();
    if (this.app.tracking && (!plan || this.app.tracking.job.gen !== plan.job.gen)) this.app.tracking = null;
    if (!stale) this.request();
  }

  done(job, { result, ms, world }) {
    if (this.pending === job) this.pending = null;
    const plan = this.planShown();
    if (!this.app.ui.track || !plan || plan.job.gen !== job.gen) return;  // for a plan no longer shown
    if (!result.tracking) return;  // the re-plan found no path: not the plan shown (cannot happen: the same plan)
    this.app.tracking = { state: 'done', key: job.key, job, run: result.tracking, timeline: trackedTimeline(result.tracking), ms, world };
    this.changed();
  }

  failed(job, e) {
    if (this.pending === job) this.pending = null;
    if (e instanceof CancelledError) { this.request(); return; }  // the worker restarted for a newer plan
    if (!this.app.ui.track) return;
    this.error = { job, message: e.message };
    if (/tracking\.seed/.test(e.message)) this.showSeedMessage(e.message);
    this.changed();
  }

  /**
   * What the Comparison card shows (tracking.js renderTracking): null when Track is off, else the run shown, or
   * why there is none yet.
   */
  view() {
    const { app } = this;
    if (!app.ui.track) return null;
    const base = { noise: app.ui.noise, seed: app.ui.seed };
    const plan = this.planShown();
    if (!plan) return { ...base, state: app.rows.multi.state === 'pending' || app.rows.multi.state === 'idle' ? 'pending' : 'none' };
    if (!plan.result.success) return { ...base, state: 'none' };
    const t = app.tracking;
    if (this.error && this.error.job.gen === plan.job.gen) return { ...base, state: 'error', message: this.error.message };
    if (t && t.job.gen === plan.job.gen) {
      const { seed, noise } = t.run.options;
      return { state: 'done', noise, seed, run: t.run, planned: plan.result.trajectory ? plan.result.trajectory.metrics : null };
    }
    return { ...base, state: 'pending' };
  }
}
