// The search, step by step (docs/web.md, "Step through the search"): with the search tree on, a player over the
// main search's expansions. Step k is the search after k expansions: the closed set is the first k expanded nodes
// (result.trace), the open set the generated nodes waiting their turn (result.trace_generated: joined after
// expansion `by`, gone from step `left`), the node of expansion k highlighted with the children it generated, and
// from the step whose node connected to the goal on, that terminal connection's curve (result.trace_connections).
import { MODE_COLORS } from './config.js';
import { modeIndex, nodeCount } from './search-nodes.js';

/** Expansions a second the player can step at. */
export const STEP_SPEEDS = [10, 50, 250, 1000];
const DEFAULT_SPEED = 250;

/**
 * Whether generated node i (of the columns, web/js/search-nodes.js) is in the open list at step k
 * (docs/result-format.md, "trace_generated").
 */
export const isOpenAt = (generated, i, k) => generated.by[i] < k && (generated.left[i] < 0 || generated.left[i] > k);

/** The indices of the generated nodes open at step k. */
export function openAt(generated, k) {
  const out = [];
  for (let i = 0, n = nodeCount(generated); i < n; i++) if (isOpenAt(generated, i, k)) out.push(i);
  return out;
}

/** The terminal connection standing at step k (the last one made in the first k expansions) and its rank, or null. */
export function connectionAt(connections, k) {
  let found = null;
  (connections || []).forEach((c, i) => { if (c.expansion < k) found = { ...c, index: i }; });
  return found;
}

const fmt = (n) => n.toLocaleString('en-US');

/** The line saying what the terminal connection did by step k, in plain words. */
export function connectionText(connections, k) {
  const c = connectionAt(connections, k);
  const first = connections && connections.length ? connections[0] : null;
  if (!c) {
    return first
      ? `No path yet: the first terminal connection succeeds at expansion ${fmt(first.expansion + 1)}.`
      : 'No terminal connection succeeded in the recorded expansions.';
  }
  const at = c.expansion + 1;
  const now = at === k ? 'Now, at' : 'At';
  const how = c.points.length ? `the ${c.mode} curve${c.word ? ` (${c.word})` : ''} to the goal was collision-free`
    : `the node itself lies in the goal region (${c.mode})`;
  const what = c.index === 0 ? 'the first path' : `a cheaper path than the one from expansion ${fmt(connections[c.index - 1].expansion + 1)}`;
  return `${now} expansion ${fmt(at)}, ${how}: ${what}, cost ${c.cost.toFixed(2)}.`;
}

/**
 * Draws step k of the search on a map (world coordinates): the closed set (each node an edge from its parent and
 * a dot, by mode), the open set (rings), the node being expanded and its new children, and the connection
 * standing at k. Returns what was drawn (the view keeps it as drawn.searchSteps; tests read it).
 */
export function drawSearchSteps(ctx, vp, { trace, generated, connections, k }) {
  vp.worldTransform(ctx);
  const r = vp.px(1.6);
  let closed = 0;
  ctx.lineWidth = vp.px(1);
  ctx.globalAlpha = 0.5;
  const tp = trace.pose, gp = generated.pose;
  for (const mode of Object.keys(MODE_COLORS)) {
    const m = modeIndex(trace, mode);
    if (m < 0) continue;
    ctx.strokeStyle = MODE_COLORS[mode];
    ctx.beginPath();
    for (let i = 0; i < k; i++) {
      if (trace.mode[i] !== m) continue;
      const x = tp[3 * i], y = tp[3 * i + 1], p = trace.parent[i];
      if (p >= 0) { ctx.moveTo(tp[3 * p], tp[3 * p + 1]); ctx.lineTo(x, y); }
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
      closed++;
    }
    ctx.stroke();
  }
  // the open set: hollow rings, darker, so that they read apart from the closed dots
  const open = openAt(generated, k);
  ctx.globalAlpha = 0.85;
  ctx.lineWidth = vp.px(1.2);
  const ring = vp.px(2.6);
  for (const mode of Object.keys(MODE_COLORS)) {
    const m = modeIndex(generated, mode);
    if (m < 0) continue;
    ctx.strokeStyle = MODE_COLORS[mode];
    ctx.beginPath();
    for (const i of open) {
      if (generated.mode[i] !== m) continue;
      const x = gp[3 * i], y = gp[3 * i + 1];
      ctx.moveTo(x + ring, y);
      ctx.arc(x, y, ring, 0, 2 * Math.PI);
    }
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  // the node of expansion k and the children it generated
  let current = null, children = 0;
  if (k > 0) {
    const n = { x: tp[3 * (k - 1)], y: tp[3 * (k - 1) + 1], theta: tp[3 * (k - 1) + 2], mode: trace.modes[trace.mode[k - 1]] };
    current = n;
    ctx.strokeStyle = '#111827';
    ctx.lineWidth = vp.px(1.5);
    ctx.beginPath();
    for (let i = 0, count = nodeCount(generated); i < count; i++) {
      if (generated.by[i] !== k - 1) continue;
      ctx.moveTo(n.x, n.y);
      ctx.lineTo(gp[3 * i], gp[3 * i + 1]);
      children++;
    }
    ctx.stroke();
    ctx.lineWidth = vp.px(2.5);
    ctx.beginPath();
    ctx.arc(n.x, n.y, vp.px(7), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillStyle = MODE_COLORS[n.mode];
    ctx.beginPath();
    ctx.arc(n.x, n.y, vp.px(4), 0, 2 * Math.PI);
    ctx.fill();
  }
  // the terminal connection standing at k: its curve, thick over a dark casing
  const c = connectionAt(connections, k);
  if (c && c.points.length > 1) {
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const [color, width] of [['#111827', 6], [MODE_COLORS[c.mode], 3.5]]) {
      ctx.strokeStyle = color;
      ctx.lineWidth = vp.px(width);
      ctx.beginPath();
      ctx.moveTo(c.points[0].x, c.points[0].y);
      for (const p of c.points.slice(1)) ctx.lineTo(p.x, p.y);
      ctx.stroke();
    }
    ctx.lineCap = 'butt';
    ctx.lineJoin = 'miter';
  }
  return { step: k, closed, open, current, children,
    connection: c ? { expansion: c.expansion, mode: c.mode, word: c.word, cost: c.cost, points: c.points.length } : null };
}

/**
 * The panel's controls: step back and forward, play and pause at a speed (play stops at each step where a terminal
 * connection succeeds), a slider over the expansions. It shows
 * while the multi-modal plan shown carries a trace (the search tree on); a new plan puts it at its last step (the
 * whole tree, as the search tree shows it without the player).
 */
export class SearchSteps {
  /** root: the panel; getResult() → the multi-modal result shown with its trace, or null; onChange(): redraw. */
  constructor(root, getResult, onChange) {
    this.root = root;
    this.getResult = getResult;
    this.onChange = onChange;
    this.result = null;
    this.k = 0;
    this.playing = false;
    this.speed = DEFAULT_SPEED;
    this.carry = 0;
    const $ = (sel) => root.querySelector(sel);
    this.el = { back: $('.ss-back'), play: $('.ss-play'), forward: $('.ss-forward'), slider: $('.ss-slider'),
      speed: $('.ss-speed'), readout: $('.ss-readout'), connection: $('.ss-connection'), jump: $('.ss-jump') };
    this.el.speed.innerHTML = STEP_SPEEDS.map((s) => `<option value="${s}"${s === this.speed ? ' selected' : ''}>${fmt(s)} / s</option>`).join('');
    this.el.back.addEventListener('click', () => { this.pause(); this.seek(this.k - 1); });
    this.el.forward.addEventListener('click', () => { this.pause(); this.seek(this.k + 1); });
    this.el.play.addEventListener('click', () => this.toggle());
    this.el.slider.addEventListener('input', () => { this.pause(); this.seek(Number(this.el.slider.value)); });
    this.el.speed.addEventListener('change', () => { this.speed = Number(this.el.speed.value); });
    this.el.jump.addEventListener('click', () => {
      const c = this.result && this.result.trace_connections && this.result.trace_connections[0];
      if (c) { this.pause(); this.seek(c.expansion + 1); }
    });
    // the keys on the panel (outside a text field): , and . step, P plays or pauses
    root.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || e.target instanceof HTMLSelectElement) return;
      if (e.key === ',' || e.key === '.') { e.preventDefault(); this.pause(); this.seek(this.k + (e.key === '.' ? 1 : -1)); }
      else if (e.key === 'p' || e.key === 'P') { e.preventDefault(); this.toggle(); }
    });
  }

  get total() { return this.result ? nodeCount(this.result.trace) : 0; }

  /** Follows the plan shown: shows or hides the panel, and puts a new trace at its last step. */
  sync() {
    const r = this.getResult();
    const traced = r && nodeCount(r.trace) && r.trace_generated ? r : null;
    if (traced !== this.result) {
      this.pause();
      this.result = traced;
      this.k = this.total;
      this.el.slider.max = String(this.total);
    }
    this.root.hidden = !traced;
    this.render();
  }

  /** What the map draws now: {trace, generated, connections, k}, or null when the panel is not showing. */
  sceneSteps() {
    if (!this.result || this.root.hidden) return null;
    const r = this.result;
    return { trace: r.trace, generated: r.trace_generated, connections: r.trace_connections || [], k: this.k };
  }

  seek(k) {
    const next = Math.max(0, Math.min(this.total, Math.round(k)));
    if (next === this.k) return;
    this.k = next;
    this.render();
    this.onChange();
  }

  toggle() { if (this.playing) this.pause(); else this.play(); }

  play() {
    if (!this.result || this.playing) return;
    if (this.k >= this.total) this.seek(0);
    this.playing = true;
    this.carry = 0;
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      this.carry += ((now - last) / 1000) * this.speed;
      last = now;
      const n = Math.floor(this.carry);
      if (n > 0) {
        this.carry -= n;
        // a successful terminal connection on the way: stop at its step, so that its moment is seen
        const at = this.nextConnectionStep();
        if (at !== null && at <= this.k + n) { this.seek(at); this.pause(); return; }
        this.seek(this.k + n);
      }
      if (this.k >= this.total) { this.pause(); return; }
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
    this.render();
  }

  /** The first step after the current one at which a terminal connection succeeds, or null. */
  nextConnectionStep() {
    for (const c of this.result.trace_connections || []) if (c.expansion + 1 > this.k) return c.expansion + 1;
    return null;
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.frame);
    this.render();
  }

  render() {
    const { back, play, forward, slider, readout, connection, jump } = this.el;
    const r = this.result, K = this.total, k = this.k;
    play.textContent = this.playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(this.playing));
    back.disabled = !r || k <= 0;
    forward.disabled = !r || k >= K;
    if (!r) return;
    slider.value = String(k);
    const open = openAt(r.trace_generated, k).length;
    const all = r.searches && r.searches.main ? r.searches.main.expansions : K;
    slider.setAttribute('aria-valuetext', `expansion ${fmt(k)} of ${fmt(K)}`);
    readout.textContent = `Expansion ${fmt(k)} of ${fmt(K)}${all > K ? ` (the first ${fmt(K)} of ${fmt(all)} recorded: Trace limit)` : ''} · closed ${fmt(k)} · open ${fmt(open)}`;
    const c = connectionAt(r.trace_connections, k);
    connection.textContent = connectionText(r.trace_connections, k);
    connection.classList.toggle('connected', !!c && c.expansion + 1 === k);
    jump.disabled = !(r.trace_connections && r.trace_connections.length);
  }
}
