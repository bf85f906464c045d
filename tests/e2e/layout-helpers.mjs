// Shared by the layout suites (layout.test.mjs, layout-windows.test.mjs): a fresh page at a hash, and the wait for
// the main map's scene to be drawn. Every wait is on a condition, never on a fixed time.
import { waitForPlan } from './helpers.mjs';

/** A fresh page (not a hash change in the same document) at `hash` of `server`, its first plan shown. */
export async function freshPage(page, server, hash, timeout = 60000) {
  await page.goto('about:blank');
  await page.goto(`${server.url}${hash}`);
  try {
    return await waitForPlan(page, 0, timeout);
  } catch (e) {
    const seen = await page.evaluate(() => {
      const a = window.quadsteerDemo;
      return a && { gen: a.gen, rows: [a.rows.multi.state, a.rows.baseline.state], baselineJob: !!a.baselineJob,
        shown: a.plans.multi && a.plans.multi.job.gen, changes: a.changeLog, status: document.querySelector('#plan-status').textContent };
    }).catch((err) => err.message);
    throw new Error(`${e.message}\nthe page: ${JSON.stringify(seen)}`);
  }
}

/** Waits until the main map's scene was drawn for the document as it is now; returns views.main.drawn. */
export async function drawnNow(page) {
  await page.waitForFunction(() => {
    const v = window.quadsteerDemo.views.main;
    return v.drawn && !v.sceneDirty && !v.frameQueued;
  });
  return page.evaluate(() => window.quadsteerDemo.views.main.drawn);
}
