// Rounding a table of costs for reading so that what is shown adds up: every row to its shown total and, where
// possible, every column to its shown total too (controlled rounding: each cell is its value rounded down or up,
// never further off). Values and targets are in units of the last digit shown (hundredths: 12.345 → 1234.5).

const EPS = 1e-6;
const floorOf = (v) => Math.floor(v + EPS);
const sum = (a) => a.reduce((s, v) => s + v, 0);
/** Can this cell be rounded up? Only when it has a fractional part (a whole number, 0 included, stays as it is). */
const roundable = (v) => v - floorOf(v) > EPS;

/**
 * `values` rounded to integers adding up to `target` (largest remainder: the largest fractional parts are rounded
 * up first); null when the target cannot be reached by rounding each value down or up.
 */
export function apportion(values, target) {
  const out = values.map(floorOf);
  let rest = target - sum(out);
  const order = values.map((v, i) => [v - out[i], i]).filter(([, i]) => roundable(values[i])).sort((a, b) => b[0] - a[0] || a[1] - b[1]);
  if (rest < 0 || rest > order.length) return null;
  for (const [, i] of order) { if (rest-- <= 0) break; out[i]++; }
  return out;
}

/**
 * The cells rounded so that row i adds up to rowTargets[i] and column j to colTargets[j]: each row apportioned
 * first, then units moved between the cells of a row (from a column over its target to one under it, along a chain
 * of rows where needed) until every column is right. null when the targets cannot all be met; then the rows alone
 * (apportionRows) still add up.
 */
export function roundTable(cells, rowTargets, colTargets) {
  const rows = apportionRows(cells, rowTargets);
  if (!rows || sum(rowTargets) !== sum(colTargets)) return null;
  const excess = () => colTargets.map((t, j) => sum(rows.map((r) => r[j])) - t);
  for (let e = excess(); e.some((x) => x !== 0); e = excess()) {
    const path = unitMoves(cells, rows, e);
    if (!path) return null;
    for (const { row, from, to } of path) { rows[row][from]--; rows[row][to]++; }
  }
  return rows;
}

/** Each row apportioned to its target, or null when one cannot be. */
export function apportionRows(cells, rowTargets) {
  const rows = cells.map((r, i) => apportion(r, rowTargets[i]));
  return rows.some((r) => !r) ? null : rows;
}

/**
 * The shortest chain of unit moves within rows that takes one unit from a column with too much to one with too
 * little (breadth first over the columns): a move takes a rounded-up unit of a cell back down and rounds up
 * another cell of the same row. null when there is none.
 */
function unitMoves(cells, rows, excess) {
  const cols = excess.length, via = new Array(cols).fill(null);
  const queue = excess.map((x, j) => (x > 0 ? j : -1)).filter((j) => j >= 0);
  const seen = new Set(queue);
  while (queue.length) {
    const from = queue.shift();
    for (let i = 0; i < rows.length; i++) {
      if (rows[i][from] <= floorOf(cells[i][from])) continue; // nothing rounded up here to give back
      for (let to = 0; to < cols; to++) {
        if (seen.has(to) || !roundable(cells[i][to]) || rows[i][to] > floorOf(cells[i][to])) continue;
        via[to] = { row: i, from, to };
        if (excess[to] < 0) return chain(via, to);
        seen.add(to);
        queue.push(to);
      }
    }
  }
  return null;
}

function chain(via, end) {
  const moves = [];
  for (let m = via[end]; m; m = via[m.from]) moves.unshift(m);
  return moves;
}
