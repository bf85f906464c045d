// Playback in time: the timeline of a plan result — its trajectory, driven in real time within the robot's limits
// (trajectory-timeline.js), or, for a result without one, the geometric path at v_ref (path-timeline.js) — and the
// player that moves the time over it (1× = real time).
import { pathTimeline } from './path-timeline.js';
import { trajectoryTimeline } from './trajectory-timeline.js';

/** The timeline of a successful result: its trajectory when it has one, else its path. */
export function buildTimeline(result, doc) {
  if (!result || !result.success) return null;
  if (result.trajectory && result.trajectory.samples && result.trajectory.samples.length) return trajectoryTimeline(result.trajectory);
  return pathTimeline(result.waypoints, doc);
}

/** Play, pause, speed and seek over [0, duration]; calls onFrame(t) whenever t changes. */
export class Player {
  constructor(onFrame) {
    this.onFrame = onFrame;
    this.t = 0;
    this.duration = 0;
    this.speed = 1;
    this.playing = false;
    this.raf = 0;
    this.last = 0;
    this.tick = this.tick.bind(this);
  }

  setDuration(d) { this.duration = d; if (this.t > d) this.seek(d); }

  play() {
    if (this.duration <= 0) return;
    if (this.t >= this.duration) this.t = 0;
    this.playing = true;
    this.last = performance.now();
    cancelAnimationFrame(this.raf);
    this.raf = requestAnimationFrame(this.tick);
    this.onFrame(this.t);
  }

  pause() { this.playing = false; cancelAnimationFrame(this.raf); this.onFrame(this.t); }
  toggle() { if (this.playing) this.pause(); else this.play(); }

  seek(t) {
    this.t = Math.max(0, Math.min(this.duration, t));
    this.onFrame(this.t);
  }

  /**
   * Pauses at t, with one frame drawn, at t: the scrubber and the step keys. (pause() then seek() would draw the
   * old time first, which sets the scrubber back to it while its own new value is being applied.)
   */
  scrub(t) {
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.seek(t);
  }

  tick(now) {
    if (!this.playing) return;
    // a frame's time stamp can be earlier than the play() that asked for it: time never runs backwards (below 0)
    const dt = Math.min(0.1, Math.max(0, now - this.last) / 1000);
    this.last = Math.max(this.last, now);
    this.t = Math.min(this.duration, this.t + dt * this.speed);
    if (this.t >= this.duration) this.playing = false;
    this.onFrame(this.t);
    if (this.playing) this.raf = requestAnimationFrame(this.tick);
  }
}
