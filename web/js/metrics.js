// The comparison table, shaped like the paper's Table III: one row per planner (Hybrid A* baseline and the
// multi-modal planner), columns length, cost, switches, reversals, expansions, time.
import { FAILURE_MESSAGES } from './config.js';

const COLUMNS = [
  ['length', 'Length<br>[m]', (v) => v.toFixed(2), 'total arc length of the path'],
  ['cost', 'Cost', (v) => v.toFixed(2), 'the extended g(n) evaluated on the path, switches included'],
  ['switches', 'Sw.', String, 'mode switches'],
  ['reversals', 'Rev.', String, 'changes of driving direction (cusps)'],
  ['expansions', 'Expan&shy;sions', thousands, 'nodes expanded by the search'],
  ['time_ms', 'Time [ms]', (v) => v.toFixed(1), 'the planner’s own time for this plan'],
];

/** rows: [{label, key, state: 'pending'|'done'|'error'|'cancelled', result, error}] */
/** 12345 → "12,345" (toLocaleString would load ICU's data on first use: 100 ms). */
function thousands(v) { return String(v).replace(/\B(?=(\d{3})+(?!\d))/g, ','); }

export function renderMetrics(table, rows, caption = '') {
  const head = `<thead><tr><th>Planner</th>${COLUMNS.map(([k, h, , tip]) => `<th data-key="${k}" title="${tip}">${h}</th>`).join('')}</tr></thead>`;
  const body = rows.map((r) => {
    let cells;
    if (r.state === 'pending') cells = `<td colspan="${COLUMNS.length}" class="muted">planning…</td>`;
    else if (r.state === 'error' || r.state === 'cancelled' || r.state === 'invalid') cells = `<td colspan="${COLUMNS.length}" class="fail">${escapeHtml(r.error || r.state)}</td>`;
    else if (!r.result) cells = `<td colspan="${COLUMNS.length}" class="muted">—</td>`;
    else if (!r.result.success) {
      const m = r.result.metrics;
      cells = `<td colspan="4" class="fail" title="${escapeHtml(FAILURE_MESSAGES[r.result.reason] || '')}">${r.result.reason}</td>` +
        `<td data-key="expansions">${COLUMNS[4][2](m.expansions)}</td><td data-key="time_ms">${COLUMNS[5][2](m.time_ms)}</td>`;
    } else {
      const m = r.result.metrics;
      cells = COLUMNS.map(([k, , f]) => `<td data-key="${k}" data-value="${m[k]}">${f(m[k])}</td>`).join('');
    }
    return `<tr data-planner="${r.key}" data-state="${r.state}" data-success="${r.result ? r.result.success : ''}"><th scope="row"><span class="row-swatch ${r.key}"></span>${r.label}</th>${cells}</tr>`;
  }).join('');
  const cols = '<colgroup><col style="width:27%"><col style="width:14%"><col style="width:14%"><col style="width:8%"><col style="width:8%"><col style="width:15%"><col style="width:14%"></colgroup>';
  table.innerHTML = (caption ? `<caption>${escapeHtml(caption)}</caption>` : '') + cols + head + `<tbody>${body}</tbody>`;
  // the better length and cost in bold, as in the paper's table
  const done = rows.filter((r) => r.state === 'done' && r.result && r.result.success);
  if (done.length === 2) for (const k of ['length', 'cost']) {
    const [a, b] = done.map((r) => r.result.metrics[k]);
    if (a !== b) table.querySelector(`tr[data-planner="${done[a < b ? 0 : 1].key}"] td[data-key="${k}"]`).classList.add('best');
  }
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}
