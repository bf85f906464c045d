// createPlanner() and the name lists of its results (docs/js-api.md#createplannerjsontext-overrides-options),
// appended to the module's loader with --post-js (wasm/CMakeLists.txt): it runs inside the module factory, where
// `Module` is the module object createQuadsteer() resolves to. The embind class PlannerHandle (wasm/bindings.cpp)
// holds the C++ world and needs .delete(); the Planner wraps it so users call dispose(), which may be called any
// number of times, and a FinalizationRegistry deletes the handle of a Planner collected without dispose().
// ES5 only: Emscripten's JS optimiser reads this file.

/** What `mode` in waypoints, trajectory samples and the trace indexes: Mode's order in the C++ core (kAllModes). */
Module['modeNames'] = Object.freeze(['ackermann', 'lateral', 'parallel', 'spin']);
/** What `phase` in trajectory samples indexes (trajectory::Phase's order). */
Module['phaseNames'] = Object.freeze(['drive', 'switch', 'steer']);

Module['createPlanner'] = (function () {
  var handles = new WeakMap();  // Planner → its PlannerHandle, until dispose()
  var registry = typeof FinalizationRegistry === 'function'
    ? new FinalizationRegistry(function (handle) { handle['delete'](); })
    : null;

  function Planner(handle) {
    var info = handle['info']();
    handles.set(this, handle);
    if (registry) registry.register(this, handle, this);
    var facts = ['scenario', 'modes', 'map', 'start', 'goal', 'warnings'];
    for (var i = 0; i < facts.length; i++) {
      Object.defineProperty(this, facts[i], { value: deepFreeze(info[facts[i]]), enumerable: true });
    }
  }

  function deepFreeze(value) {
    if (value && typeof value === 'object') {
      Object.keys(value).forEach(function (k) { deepFreeze(value[k]); });
      Object.freeze(value);
    }
    return value;
  }

  function live(planner, method) {
    var handle = handles.get(planner);
    if (handle) return handle;
    if (planner instanceof Planner) {
      throw new Error('planner.' + method + '(): this Planner was disposed; create another with createPlanner()');
    }
    throw new Error('planner.' + method + '(): not called on a Planner (call it as planner.' + method + '(…))');
  }

  /** Plans a request ({start, goal, trace, trajectory}, each optional) in the kept world. */
  Planner.prototype['plan'] = function (request) {
    return live(this, 'plan')['plan'](request);
  };

  /** Plans a request ({start, goal, tracking, raw}, each optional) and tracks its trajectory in the kept world. */
  Planner.prototype['track'] = function (request) {
    return live(this, 'track')['track'](request);
  };

  /** Frees the C++ world. Harmless to call again; plan() afterwards throws. */
  Planner.prototype['dispose'] = function () {
    var handle = handles.get(this);
    if (!handle) return;
    handles['delete'](this);
    if (registry) registry.unregister(this);
    handle['delete']();
  };

  Object.defineProperty(Planner.prototype, 'disposed', {
    get: function () { return !handles.has(this); },
  });

  return function createPlanner(jsonText, overrides, options) {
    return new Planner(Module['PlannerHandle']['create'](jsonText, overrides, options));
  };
})();
