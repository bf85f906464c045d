// The first-use hint on the map ("Drag the start or the goal robot to move it; its round handle turns it"): shown
// on a first visit until its × is pressed or the user first moves the start or goal on the map (the editor's 'pose'
// edit), then never again in this browser (localStorage). It stands over a corner of the map canvas that is clear of
// the start and goal robots, their heading handles and labels, and moves to another corner when they come under it.
import { headingLength } from './render.js';
import { robotOf } from './robot-draw.js';

export const HINT_KEY = 'quadsteer:drag-hint-dismissed';
const GAP = 8; // px between the hint and what it must not cover, and from the canvas's edges

function remembered() {
  try { return localStorage.getItem(HINT_KEY) === '1'; } catch { return false; }
}

function remember() {
  try { localStorage.setItem(HINT_KEY, '1'); } catch { /* storage refused: the hint goes for this page only */ }
}

const meets = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0);
const area = (a, b) => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));

export class DragHint {
  /**
   * el: the hint (#drag-hint, inside the map's row); view: the main WorldView; state: the ScenarioState;
   * titled(): whether the map has a title under its legend (side by side), which the hint then stays below.
   */
  constructor(el, view, state, titled = () => false) {
    this.el = el;
    this.titled = titled;
    this.view = view;
    this.state = state;
    this.corner = '';
    this.el.querySelector('button').addEventListener('click', () => this.dismiss(true));
    state.addEventListener('change', (e) => { if (e.detail.kind === 'pose') this.dismiss(false); });
    this.el.hidden = remembered();
    // placed each time the map is drawn (the view, the poses or the canvas's size may have changed)
    view.overlays.push(() => this.place());
  }

  get shown() { return !this.el.hidden; }

  /** Hides the hint for good; `focusMap`: its × was pressed, so the focus goes on to the map rather than nowhere. */
  dismiss(focusMap) {
    if (this.el.hidden) return;
    this.el.hidden = true;
    remember();
    if (focusMap) this.view.canvas.focus({ preventScroll: true });
  }

  /** The boxes (canvas CSS px) the hint must leave clear: each robot with its heading handle, and the pose labels. */
  keepClear() {
    const doc = this.state.doc, vp = this.view.vp, robot = robotOf(doc);
    const boxes = [];
    const reach = Math.hypot(robot.length, robot.width) / 2 + headingLength(vp, robot) + vp.px(10);
    for (const p of [doc.start, doc.goal]) {
      if (!p) continue;
      const [x, y] = vp.toScreen(p.x, p.y), r = reach / vp.px(1);
      boxes.push({ x0: x - r, y0: y - r, x1: x + r, y1: y + r });
    }
    for (const l of (this.view.drawn && this.view.drawn.labels) || []) boxes.push(l);
    return boxes.map((b) => ({ x0: b.x0 - GAP, y0: b.y0 - GAP, x1: b.x1 + GAP, y1: b.y1 + GAP }));
  }

  /** Puts the hint in the first corner (top right, bottom right, top left, bottom left) that covers nothing kept clear. */
  place() {
    if (this.el.hidden) return;
    const c = this.view.canvas, w = this.el.offsetWidth, h = this.el.offsetHeight;
    const W = c.clientWidth, H = c.clientHeight;
    if (!w || !W) return;
    // below the legend (and the title) at the top, above the scale bar at the bottom
    const top = this.titled() ? 54 : 34, bottom = H - h - 40, left = 44, right = W - w - GAP;
    const corners = { 'top-right': [right, top], 'bottom-right': [right, bottom], 'top-left': [left, top], 'bottom-left': [left, bottom] };
    const clear = this.keepClear();
    let best = null;
    for (const [name, [x, y]] of Object.entries(corners)) {
      const box = { x0: x, y0: y, x1: x + w, y1: y + h };
      const covered = clear.reduce((s, b) => s + (meets(box, b) ? area(box, b) : 0), 0);
      if (!best || covered < best.covered) best = { name, x, y, covered };
      if (covered === 0) break;
    }
    const x = Math.round(c.offsetLeft + best.x), y = Math.round(c.offsetTop + best.y);
    const key = `${best.name}:${x}:${y}`;
    if (key === this.corner) return;
    this.corner = key;
    this.el.dataset.corner = best.name;
    this.el.style.transform = `translate(${x}px, ${y}px)`;
  }
}
