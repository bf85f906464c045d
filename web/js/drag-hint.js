// The first-use hint on the map ("Drag the start or the goal robot to move it; its round handle turns it"): shown
// on a first visit until its × is pressed or the user first moves the start or goal on the map (the editor's 'pose'
// edit), then never again in this browser (localStorage). It stands in a corner of the map's drawing area that is
// clear of the band (title, legend, scale bar), the axis labels, the start and goal robots, their heading handles and
// labels, and the paths, and moves elsewhere when one of them comes under it.
import { mapBoxes, placeBox } from './clear-place.js';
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

export class DragHint {
  /**
   * el: the hint (#drag-hint, inside the map's row); view: the main WorldView; state: the ScenarioState.
   */
  constructor(el, view, state) {
    this.el = el;
    this.view = view;
    this.state = state;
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

  /**
   * Puts the hint where it covers none of the map's title, legend, scale bar and axis labels, the start and goal
   * robots with their heading handles and labels, and the paths (clear-place.js): the first clear corner of the
   * drawing area (top right, bottom right, top left, bottom left), else the clear place nearest its edge, else the
   * place that covers least (never the band's title, legend or scale bar while any other place is left).
   */
  place() {
    if (this.el.hidden) return;
    const c = this.view.canvas, d = this.view.drawn;
    if (!c.clientWidth || !d) return;
    const a = d.area, bounds = { x0: a.x0 + GAP, y0: a.y0 + GAP, x1: a.x1 - GAP, y1: a.y1 - GAP };
    // never wider than the drawing area (side by side the map is half the row), nor than app.css says
    const maxWidth = `min(300px, calc(50% - 24px), ${Math.max(120, Math.floor(bounds.x1 - bounds.x0))}px)`;
    if (this.maxWidth !== maxWidth) { this.maxWidth = maxWidth; this.el.style.maxWidth = maxWidth; }
    const w = this.el.offsetWidth, h = this.el.offsetHeight;
    if (!w) return;
    // placed again only when the map was drawn anew (the view, the poses, the paths or the canvas's size changed)
    if (this.placedFor && this.placedFor.d === d && this.placedFor.w === w && this.placedFor.h === h) return;
    this.placedFor = { d, w, h };
    const vp = this.view.vp, robot = robotOf(this.state.doc);
    const reach = (Math.hypot(robot.length, robot.width) / 2 + headingLength(vp, robot) + vp.px(10)) / vp.px(1);
    const boxes = mapBoxes(this.view, this.state.doc, { gap: GAP, reach, pathPad: 6 });
    const best = placeBox(w, h, bounds, boxes);
    const x = Math.round(c.offsetLeft + best.x), y = Math.round(c.offsetTop + best.y);
    this.el.dataset.corner = best.name;
    this.el.style.transform = `translate(${x}px, ${y}px)`;
  }
}
