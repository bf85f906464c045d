// The tab bar as the WAI-ARIA tabs pattern (APG, "Tabs with automatic activation"): each tab names its panel
// (aria-controls, in index.html) and each panel its tab (aria-labelledby); only the selected tab is in the Tab
// order (roving tabindex); Left/Right go to the previous/next tab (wrapping round), Home/End to the first/last, and
// the tab reached is selected at once through the page's own select(name) (main.js showTab).

/** The keys a focused tab uses itself; the page's shortcuts (main.js ownsKey) leave them to it. */
export const TAB_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'Home', 'End']);

export class TabBar {
  /** list: the role=tablist element; select(name): shows the tab of that data-tab name (and calls show()). */
  constructor(list, select) {
    this.list = list;
    this.tabs = [...list.querySelectorAll('[role="tab"]')];
    this.select = select;
    for (const tab of this.tabs) tab.addEventListener('click', () => select(tab.dataset.tab));
    list.addEventListener('keydown', (e) => this.key(e));
  }

  key(e) {
    const i = this.tabs.indexOf(e.target);
    if (i < 0 || !TAB_KEYS.has(e.key) || e.altKey || e.ctrlKey || e.metaKey) return;
    const n = this.tabs.length;
    const j = { ArrowLeft: (i - 1 + n) % n, ArrowRight: (i + 1) % n, Home: 0, End: n - 1 }[e.key];
    e.preventDefault();
    this.tabs[j].focus();
    this.select(this.tabs[j].dataset.tab);
  }

  /** Marks `name` selected: aria-selected, the roving tabindex and the .active look. */
  show(name) {
    for (const tab of this.tabs) {
      const on = tab.dataset.tab === name;
      tab.classList.toggle('active', on);
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
    }
  }
}
