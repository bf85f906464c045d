// Type-checked with the package's declarations (tsc --noEmit --strict) by tests/node/package-consumer.test.mjs:
// what a TypeScript user writes compiles, and what they must not write does not (the @ts-expect-error lines).
import loadDefault, { loadQuadsteer, type PlanResult } from 'quadsteer';

export async function shortest(text: string): Promise<number | null> {
  const qs = await loadQuadsteer({ root: false });
  const result: PlanResult = qs.plan(text, { modes: ['ackermann', 'parallel'], max_expansions: 50000 });
  if (!result.success) return null;
  const xyt: Float64Array = result.waypointArray;
  let last = 0;
  for (let i = 0; i + 2 < xyt.length; i += 3) last = Math.hypot(xyt[i], xyt[i + 1]);
  const planner = qs.createPlanner(text);
  try {
    const moved = planner.plan({ goal: { x: 3, y: 2, theta: null } });
    console.log(moved.success, moved.metrics.cost, last);
  } finally {
    planner.dispose();
  }
  // @ts-expect-error: 'hovercraft' is not a mode
  qs.plan(text, { modes: ['hovercraft'] });
  // @ts-expect-error: the cost is a number, not a string
  const wrong: string = result.metrics.cost;
  void wrong;
  return result.metrics.cost;
}

export const sameLoader: typeof loadQuadsteer = loadDefault;  // the default export is the loader too
