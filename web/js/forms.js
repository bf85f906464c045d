// The parameter panels: map, start and goal (with the goal region: any heading, position and heading tolerance),
// modes and the objective (Minimise: cost | driving time), robot (Table I), weights (Table II), planner, trajectory.
// Each field shows its unit and default; a value is checked locally, then in the scenario by the module's
// validateScenario (through the worker), and refused at the field with the message when either says no.
import { DEG, GOAL_TOLERANCE_FIELDS, MODES, OBJECTIVES, OBJECTIVE_FIELD, PLANNER_FIELDS, ROBOT_FIELDS, TRAJECTORY_FIELDS, WEIGHT_FIELDS, checkField } from './config.js';
import { ROBOT_DEFAULTS } from './robot-draw.js';
import { anyHeading } from './state.js';

export function getPath(obj, path) {
  return path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
}

export function setPath(obj, path, value) {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) o = o[k] ?? (o[k] = {});
  if (value === undefined) delete o[keys[keys.length - 1]];
  else o[keys[keys.length - 1]] = value;
}

const fmt = (v) => (typeof v === 'number' ? String(+v.toPrecision(10)) : String(v));

const MAP_FIELDS = [
  { key: 'width', label: 'Width', unit: 'm', gt: 0, path: 'map.width' },
  { key: 'height', label: 'Height', unit: 'm', gt: 0, path: 'map.height' },
  { key: 'resolution', label: 'Resolution', unit: 'm', gt: 0, def: 0.05, path: 'map.resolution' },
];
const poseFields = (name) => [
  { key: 'x', label: 'x', unit: 'm', path: `${name}.x` },
  { key: 'y', label: 'y', unit: 'm', path: `${name}.y` },
  { key: 'theta', label: 'θ', unit: '°', path: `${name}.theta`, scale: DEG },
];

const ANY_HEADING = 'goal.any_heading'; // the checkbox's key in this.inputs (not a scenario path)

/**
 * Accepted but worth a warning at the field (the module's validateScenario warns the same): a wheelbase longer
 * than the body or a track wider than it puts the wheels outside the body, and the planner checks only the body.
 */
const BODY_CHECKS = {
  'robot.wheelbase': { body: 'length', words: 'body length' },
  'robot.track': { body: 'width', words: 'body width' },
};

export class ParamForms {
  /** validate(text) → Promise<{ok, errors, warnings}> */
  constructor(root, state, validate) {
    this.root = root;
    this.state = state;
    this.validate = validate;
    this.inputs = new Map(); // path → {field, input, msg}
    this.refused = new Map(); // path → the text refused there: its message stands while the field still shows it
    this.commits = new Map(); // path → the number of its newest commit or typing: an older answer is not applied
    this.build();
  }

  build() {
    const q = (sel) => this.root.querySelector(sel);
    this.fields(q('#fields-map'), MAP_FIELDS);
    this.fields(q('#fields-start'), poseFields('start'));
    this.fields(q('#fields-goal'), poseFields('goal'));
    this.goalRegion(q('#fields-goal-region'));
    this.fields(q('#fields-robot'), ROBOT_FIELDS.map((f) => ({ ...f, path: `robot.${f.key}` })));
    this.fields(q('#fields-weights'), WEIGHT_FIELDS.map((f) => ({ ...f, path: `planner.${f.key}` })));
    this.fields(q('#fields-planner'), PLANNER_FIELDS.filter((f) => f !== OBJECTIVE_FIELD).map((f) => ({ ...f, path: `planner.${f.key}` })));
    this.objective(q('#fields-objective'));
    this.fields(q('#fields-trajectory'), TRAJECTORY_FIELDS.map((f) => ({ ...f, path: `trajectory.${f.key}` })));
    // mode selectors for start and goal
    for (const name of ['start', 'goal']) {
      const sel = q(`#${name}-mode`);
      const msg = sel.parentElement.querySelector('.msg') || sel.parentElement.appendChild(el('div', 'msg'));
      this.inputs.set(`${name}.mode`, { field: { path: `${name}.mode` }, input: sel, msg });
      sel.addEventListener('change', () => this.commit(`${name}.mode`, sel.value || undefined, sel));
    }
    // mode checkboxes
    const box = q('#fields-modes');
    const msg = el('div', 'msg');
    for (const m of MODES) {
      const label = el('label', `mode-check mode-${m}`);
      const cb = el('input');
      cb.type = 'checkbox';
      cb.value = m;
      cb.id = `mode-${m}`;
      label.append(cb, el('span', 'swatch'), document.createTextNode(m));
      box.append(label);
      cb.addEventListener('change', () => {
        const modes = MODES.filter((k) => box.querySelector(`#mode-${k}`).checked);
        if (!cb.checked && this.offerModeChange(modes, cb, msg)) return;
        this.commit('planner.modes', modes, cb);
      });
    }
    box.append(msg);
    this.inputs.set('planner.modes', { field: { path: 'planner.modes' }, input: box, msg });
  }

  fields(container, list) {
    for (const f of list) {
      const row = el('div', 'field');
      const label = el('label');
      const id = 'f-' + f.path.replace(/\./g, '-');
      label.htmlFor = id;
      label.textContent = f.label;
      if (f.tip) label.title = f.tip;
      let input;
      if (f.kind === 'select') {
        input = el('select');
        for (const o of f.options) input.append(new Option(o, o));
      } else if (f.kind === 'checkbox') {
        input = el('input');
        input.type = 'checkbox';
      } else {
        input = el('input');
        input.type = 'text';
        input.inputMode = 'decimal';
        input.autocomplete = 'off';
        input.spellcheck = false;
      }
      input.id = id;
      input.dataset.path = f.path;
      const unit = el('span', 'unit');
      unit.textContent = f.unit || '';
      const def = el('span', 'default');
      if (f.def !== undefined) {
        // a default without a number (null) is written in words: v_max's is the robot's v_ref
        def.textContent = `default ${f.defText ?? fmt(f.def)}`;
        def.title = 'click to reset to the default';
        def.addEventListener('click', () => {
          if (f.kind === 'checkbox') input.checked = f.def; else input.value = f.def === null ? '' : fmt(f.def);
          this.commitField(f, input);
        });
      }
      const msg = el('div', 'msg');
      if (f.kind === 'checkbox') row.classList.add('checkbox');
      row.append(label, input, unit, def, msg);
      if (BODY_CHECKS[f.path]) row.append(el('div', 'warn'));
      container.append(row);
      this.inputs.set(f.path, { field: f, input, msg });
      input.addEventListener('change', () => this.commitField(f, input));
      input.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); this.commitField(f, input); } });
      input.addEventListener('input', () => {
        this.supersede(f.path); // newer text: the answer to an earlier commit of this field no longer applies
        const err = checkField(f, input.value);
        this.refuse(f.path, err);
      });
    }
  }

  /**
   * "Minimise: cost | driving time" — planner.objective as a two-option radio group drawn as a segmented control
   * (the radios stay focusable: Tab reaches the chosen one, the arrow keys choose the other). The default (cost)
   * leaves the key out, like every other field; the hint under it says what the chosen objective counts.
   */
  objective(container) {
    const f = OBJECTIVE_FIELD, path = `planner.${f.key}`;
    container.title = f.tip;
    const legend = el('legend');
    legend.textContent = `${f.label}:`;
    const group = el('div', 'segmented');
    for (const o of f.options) {
      const label = el('label', 'segment');
      const radio = el('input');
      radio.type = 'radio';
      radio.name = 'objective';
      radio.value = o;
      radio.id = `objective-${o}`;
      radio.dataset.path = path;
      label.title = OBJECTIVES[o].tip;
      label.append(radio, document.createTextNode(OBJECTIVES[o].label));
      group.append(label);
      radio.addEventListener('change', () => { if (radio.checked) this.commit(path, o === f.def ? undefined : o, radio); });
    }
    const hint = el('p', 'hint objective-hint');
    hint.id = 'objective-hint';
    const msg = el('div', 'msg');
    container.append(legend, group, hint, msg);
    this.inputs.set(path, { field: { ...f, path }, input: container, msg });
  }

  /** The goal region: the "any heading" checkbox (goal.theta = null) and the goal.tolerance fields. */
  goalRegion(container) {
    const row = el('div', 'field checkbox');
    const label = el('label');
    const cb = el('input');
    cb.type = 'checkbox';
    cb.id = 'f-goal-any_heading';
    label.htmlFor = cb.id;
    label.textContent = 'Any heading';
    label.title = 'the path may end at any heading: the goal is sent with "theta": null (its θ and heading tolerance do not apply)';
    const msg = el('div', 'msg');
    row.append(label, cb, el('span', 'unit'), el('span', 'default'), msg);
    container.append(row);
    this.inputs.set(ANY_HEADING, { field: { path: ANY_HEADING, kind: 'checkbox' }, input: cb, msg });
    cb.addEventListener('change', () => this.setAnyHeading(cb.checked, cb));
    this.fields(container, GOAL_TOLERANCE_FIELDS.map((f) => ({ ...f, path: `goal.tolerance.${f.key}` })));
  }

  /**
   * Ticks or unticks "any heading" as one edit: on, goal.theta becomes null and the heading tolerance (which no
   * longer applies) is taken out; off, both come back as they were (θ 0° when the goal never had one).
   */
  setAnyHeading(on, input) {
    const goal = this.state.doc.goal;
    if (on === anyHeading(goal)) return;
    if (on) this.savedHeading = { theta: goal.theta, theta_deg: goal.tolerance && goal.tolerance.theta_deg };
    const saved = this.savedHeading || {};
    this.commit(ANY_HEADING, on, input, {
      errorPaths: ['goal.theta', 'goal.tolerance'],
      apply: (d) => {
        if (on) {
          d.goal.theta = null;
          if (d.goal.tolerance) delete d.goal.tolerance.theta_deg;
        } else {
          d.goal.theta = typeof saved.theta === 'number' ? saved.theta : 0;
          if (saved.theta_deg !== undefined) (d.goal.tolerance ||= {}).theta_deg = saved.theta_deg;
        }
      },
    });
  }

  commitField(f, input) {
    if (f.kind === 'checkbox') {
      const v = input.checked;
      return this.commit(f.path, f.def !== undefined && v === f.def ? undefined : v, input);
    }
    const raw = input.value.trim();
    const err = checkField(f, raw);
    if (err) { this.supersede(f.path); return this.refuse(f.path, err); }
    let value;
    if (f.kind === 'select') value = raw;
    else if (raw === '') value = f.def === undefined ? NaN : undefined;
    else value = Number(raw) * (f.scale || 1);
    if (Number.isNaN(value)) { this.supersede(f.path); return this.refuse(f.path, 'required'); }
    if (f.def !== undefined && (value === f.def || value === undefined)) value = undefined; // the default: leave the key out
    this.commit(f.path, value, input);
  }

  /**
   * Sets path = value (or runs opts.apply on the document) if the module accepts the scenario so changed;
   * otherwise shows why at the field. opts.errorPaths: the scenario paths whose errors are this field's own.
   */
  async commit(path, value, input, opts = {}) {
    const apply = opts.apply || ((d) => {
      if (path === 'planner.modes' && value.length === 3 && ['ackermann', 'lateral', 'parallel'].every((m) => value.includes(m)) && d.planner) delete d.planner.modes;
      else setPath(d, path, value);
    });
    const mine = opts.errorPaths || [path];
    const serial = this.supersede(path);
    const typed = textOf(input);
    if (path === 'planner.modes' && value.length === 0) return this.refuse(path, 'enable at least one mode');
    const text = this.state.candidateText(apply);
    if (text === this.state.toText()) { this.mark(path, ''); this.refresh(path); return; } // nothing changes
    let report;
    try {
      report = await this.validate(text);
    } catch (e) {
      if (this.commits.get(path) === serial) this.refuse(path, e.message, typed);
      return;
    }
    // Validation takes a moment (the first one loads the module): meanwhile the field may have been typed in or set
    // again — back to its value, say. Then this answer is about a value no longer there: neither marked nor applied.
    if (this.commits.get(path) !== serial) return;
    if (!report.ok) {
      const own = report.errors.filter((e) => mine.some((p) => e.path === p || e.path.startsWith(p + '[') || e.path.startsWith(p + '.')));
      const shown = (own.length ? own : report.errors).map((e) => (own.length ? e.message : `${e.path}: ${e.message}`));
      this.refresh(path); // the value in force again; the message says why the one typed was not taken
      this.refuse(path, `refused: ${shown.join('; ')}`, typed);
      return;
    }
    this.mark(path, '');
    if (path.startsWith('map.') && ['width', 'height', 'resolution'].includes(path.slice(4))) {
      this.state.setMapGeometry({ [path.slice(4)]: value ?? 0.05 });
    } else {
      this.state.edit(apply, 'param');
    }
  }

  /**
   * Unticking the mode the start (or the goal) is in: instead of the validator's refusal, says so at the modes and
   * offers one button that unticks it and moves the start to the first mode left (and a goal mode no longer
   * enabled to any mode), as one undoable edit. True when the offer is made (the box is ticked again meanwhile).
   */
  offerModeChange(modes, cb, msg) {
    const doc = this.state.doc, startMode = (doc.start && doc.start.mode) || 'ackermann';
    const goalMode = doc.goal && doc.goal.mode;
    const startOff = !modes.includes(startMode), goalOff = !!goalMode && !modes.includes(goalMode);
    if (!modes.length || (!startOff && !goalOff)) return false;
    cb.checked = true;
    const newStart = startOff ? modes[0] : startMode;
    const said = [startOff && `the start is in ${startMode}`, goalOff && `the goal asks for ${goalMode}`].filter(Boolean).join(' and ');
    const changes = [startOff && `start in ${newStart}`, goalOff && 'let the goal be reached in any mode'].filter(Boolean).join(' and ');
    const button = el('button', 'mode-offer');
    button.type = 'button';
    button.textContent = `Untick ${cb.value} and ${changes}`;
    msg.replaceChildren(document.createTextNode(`${cb.value} cannot be unticked as it is: ${said}. `), button);
    msg.dataset.offer = cb.value;
    button.addEventListener('click', () => {
      delete msg.dataset.offer;
      msg.replaceChildren();
      this.commit('planner.modes', modes, cb, {
        errorPaths: ['planner.modes', 'start.mode', 'goal.mode'],
        apply: (d) => {
          if (modes.length === 3 && ['ackermann', 'lateral', 'parallel'].every((m) => modes.includes(m)) && d.planner) delete d.planner.modes;
          else setPath(d, 'planner.modes', modes);
          if (startOff) d.start.mode = newStart;
          if (goalOff) delete d.goal.mode;
        },
      });
    });
    button.focus();
    return true;
  }

  /** A newer commit (or newer text) of a field: returns its number, which an answer must still match. */
  supersede(path) {
    const n = (this.commits.get(path) || 0) + 1;
    this.commits.set(path, n);
    return n;
  }

  /** A message refusing the text `typed` (by default the field's) at the field; '' clears it. */
  refuse(path, message, typed) {
    this.mark(path, message);
    const item = this.inputs.get(path);
    if (message && item) this.refused.set(path, typed ?? textOf(item.input));
  }

  mark(path, message) {
    const item = this.inputs.get(path);
    if (!item) return;
    if (!message) this.refused.delete(path);
    item.msg.textContent = message;
    item.input.classList.toggle('invalid', !!message);
    item.input.setAttribute('aria-invalid', message ? 'true' : 'false');
  }

  /** Clears every field's message: a whole new scenario came in, so earlier refusals no longer apply. */
  clearAllMarks() {
    for (const path of this.inputs.keys()) this.mark(path, '');
    this.scenarioMarks = new Set();
  }

  /** Clears the marks that showErrors placed (a refused value's message goes as refresh() says). */
  clearMarks() {
    for (const p of this.scenarioMarks || []) this.mark(p, '');
    this.scenarioMarks = new Set();
  }

  /** Places the module's errors (a scenario that came in whole: URL, import) next to their fields; returns the rest. */
  showErrors(errors) {
    const rest = [];
    for (const e of errors) {
      const path = [...this.inputs.keys()].find((p) => e.path === p || e.path.startsWith(p + '[') || e.path.startsWith(p + '.'));
      if (path) { this.mark(path, e.message); (this.scenarioMarks ||= new Set()).add(path); }
      else rest.push(e);
    }
    return rest;
  }

  /**
   * Shows the state's values (all fields, or one path restored after a refusal). After an edit, undo or load (all
   * fields), a refusal no longer applies where the field shows the value in force again: its message goes. Only
   * the field being typed in that still holds the refused text keeps it (and its message).
   */
  refresh(only = null) {
    const doc = this.state.doc;
    bodyWarnings(this.inputs, doc);
    if (!only) {
      for (const [path, typed] of [...this.refused]) {
        const item = this.inputs.get(path);
        const kept = item && document.activeElement === item.input && typed !== undefined && item.input.value === typed;
        if (!kept) this.mark(path, '');
      }
    }
    const modes = this.state.modes;
    const any = anyHeading(doc.goal);
    // with any heading, the goal's θ and heading tolerance do not apply
    for (const p of ['goal.theta', 'goal.tolerance.theta_deg']) {
      const item = this.inputs.get(p);
      if (!item) continue;
      item.input.disabled = any;
      item.input.closest('.field').classList.toggle('disabled', any);
    }
    for (const [path, { field, input }] of this.inputs) {
      if (only && path !== only) continue;
      if (path === ANY_HEADING) { input.checked = any; continue; }
      if (path === 'goal.theta' && any) { input.value = ''; input.placeholder = 'any'; continue; }
      if (path === 'planner.modes') {
        for (const m of MODES) input.querySelector(`#mode-${m}`).checked = modes.includes(m);
        continue;
      }
      if (field.kind === 'objective') {
        const v = getPath(doc, path) ?? field.def;
        for (const r of input.querySelectorAll('input[type=radio]')) r.checked = r.value === v;
        input.classList.toggle('changed', v !== field.def);
        input.querySelector('.objective-hint').textContent = (OBJECTIVES[v] || OBJECTIVES[field.def]).tip;
        continue;
      }
      if (path === 'start.mode' || path === 'goal.mode') {
        const cur = getPath(doc, path) || (path === 'start.mode' ? 'ackermann' : '');
        input.replaceChildren();
        if (path === 'goal.mode') input.append(new Option('any mode', ''));
        for (const m of MODES) if (modes.includes(m) || m === cur) input.append(new Option(m, m));
        input.value = cur;
        continue;
      }
      const row = input.closest('.field');
      if (row) row.classList.toggle('changed', field.def !== undefined && getPath(doc, path) !== undefined && getPath(doc, path) !== field.def);
      if (document.activeElement === input && !only) continue; // being typed in: keep the text
      let v = getPath(doc, path);
      if (v === undefined) v = field.def;
      if (field.kind === 'checkbox') { input.checked = !!v; continue; }
      input.placeholder = field.placeholder || '';
      if (v === undefined || v === null) { input.value = ''; continue; }
      input.value = typeof v === 'number' ? fmt(field.scale ? +(v / field.scale).toFixed(2) : v) : v;
    }
  }
}

/** The text a field holds (a checkbox, a radio or the mode box: none, their state is the value in force once refreshed). */
function textOf(input) {
  return input && input.type !== 'checkbox' && input.type !== 'radio' && typeof input.value === 'string' ? input.value : undefined;
}

/** The warnings of BODY_CHECKS under their fields (.warn), for the robot in force; inputs: path → {input}. */
function bodyWarnings(inputs, doc) {
  const robot = { ...ROBOT_DEFAULTS, ...(doc && doc.robot) };
  for (const [path, { body, words }] of Object.entries(BODY_CHECKS)) {
    const item = inputs.get(path);
    const warn = item && item.input.closest('.field').querySelector('.warn');
    if (!warn) continue;
    const v = robot[path.slice('robot.'.length)], b = robot[body];
    warn.textContent = v > b ? `⚠ ${fmt(v)} m exceeds the ${words} ${fmt(b)} m: the wheels lie outside the collision footprint (the planner checks the body only)` : '';
  }
}

function el(tag, cls) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
}
