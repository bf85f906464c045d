// The only place the page reaches the planner: a classic Web Worker holding one instance of the WebAssembly module
// (web/wasm/quadsteer.{js,wasm}, docs/js-api.md). Message protocol (docs/web.md#worker-protocol):
//   worker → page, once: {type: 'ready', version} or {type: 'fatal', message}
//   page → worker:       {id, op, args: [...]}
//   worker → page:       {id, ok: true, result, ms} | {id, ok: false, error: {message}}
// ops: version · validate(text) · plan({text, overrides, trace}) · curve(mode, from, to, robotText)
//      · wheelStates(mode, v, phi, robotText)
// plan validates first and answers {invalid: true, errors, warnings} for a scenario with errors (no throw), so
// the page can put each message next to its field. The worker answers one request at a time, in order; a long
// plan is cancelled by terminating the worker (worker-client.js starts a fresh one).
'use strict';
importScripts('wasm/quadsteer.js');

const modulePromise = createQuadsteer({ locateFile: (f) => 'wasm/' + f });

const OPS = {
  version: (qs) => qs.version(),
  validate: (qs, text) => qs.validateScenario(text),
  plan(qs, { text, overrides, trace }) {
    const report = qs.validateScenario(text);
    if (!report.ok) return { invalid: true, errors: report.errors, warnings: report.warnings };
    const run = trace ? qs.planWithTrace : qs.plan;
    return overrides ? run(text, overrides) : run(text);
  },
  curve: (qs, mode, from, to, robotText) => (robotText ? qs.curve(mode, from, to, robotText) : qs.curve(mode, from, to)),
  wheelStates: (qs, mode, v, phi, robotText) =>
    robotText ? qs.wheelStates(mode, v, phi, robotText) : qs.wheelStates(mode, v, phi),
};

modulePromise.then(
  (qs) => postMessage({ type: 'ready', version: qs.version() }),
  (e) => postMessage({ type: 'fatal', message: String((e && e.message) || e) }),
);

self.onmessage = async (event) => {
  const { id, op, args = [] } = event.data;
  let qs;
  try {
    qs = await modulePromise;
  } catch (e) {
    postMessage({ id, ok: false, error: { message: 'the planner module failed to load: ' + ((e && e.message) || e) } });
    return;
  }
  const fn = OPS[op];
  if (!fn) {
    postMessage({ id, ok: false, error: { message: `unknown op "${op}"` } });
    return;
  }
  const t0 = performance.now();
  try {
    const result = fn(qs, ...args);
    const ms = performance.now() - t0;
    const transfer = result && result.waypointArray ? [result.waypointArray.buffer] : [];
    postMessage({ id, ok: true, result, ms }, transfer);
  } catch (e) {
    postMessage({ id, ok: false, error: { message: String((e && e.message) || e) } });
  }
};
