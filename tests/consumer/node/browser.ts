// The same package seen by a bundler or a browser project (moduleResolution "bundler", the "import" condition):
// type-checked by tests/node/package-consumer.test.mjs with tsconfig.bundler.json.
import loadQuadsteer from 'quadsteer';

export async function planInPage(text: string): Promise<Float64Array> {
  const qs = await loadQuadsteer({ locateFile: (file: string) => `/assets/${file}` });
  const result = qs.plan(text);
  return result.waypointArray;
}
