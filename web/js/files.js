// Downloads and uploads: scenario JSON (the documented format), the path and the trajectory as CSV (the columns
// of the CLI's --csv and --trajectory-csv, docs/result-format.md, numbers written like the CLI), and the map view
// as PNG.

/**
 * A double as C's %g with the least precision of 15, 16, 17 that reads back exactly, and −0 as "0" (as
 * io::exact_number: a cell "-0" reads as a sign where there is none).
 */
export function formatNumber(x) {
  if (x === 0) return '0'; // −0 too
  for (const p of [15, 16, 17]) {
    const s = formatG(x, p);
    if (p === 17 || Number(s) === x) return s;
  }
  return String(x);
}

function formatG(x, p) {
  const [mant, expText] = x.toExponential(p - 1).split('e');
  const e = Number(expText);
  if (e < -4 || e >= p) {
    const m = stripZeros(mant);
    return `${m}e${e < 0 ? '-' : '+'}${String(Math.abs(e)).padStart(2, '0')}`;
  }
  return stripZeros(x.toFixed(Math.max(0, p - 1 - e)));
}

function stripZeros(s) { return s.includes('.') ? s.replace(/0+$/, '').replace(/\.$/, '') : s; }

export const CSV_HEADER = 's,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed';

/** The waypoints as CSV, one row each after the header line, "\n" line ends. */
export function pathToCsv(waypoints) {
  const f = formatNumber;
  const lines = [CSV_HEADER];
  for (const w of waypoints || []) {
    const wheels = w.wheels.flatMap((h) => [f(h.angle), f(h.speed)]);
    lines.push([f(w.s), f(w.x), f(w.y), f(w.theta), w.mode, String(w.direction), f(w.steer), ...wheels].join(','));
  }
  return lines.join('\n') + '\n';
}

export const TRAJECTORY_CSV_HEADER = 't,x,y,theta,mode,direction,phase,segment,s,v,a,vx,vy,omega,' +
  'fl_angle,fl_rate,fl_speed,fr_angle,fr_rate,fr_speed,rl_angle,rl_rate,rl_speed,rr_angle,rr_rate,rr_speed';

/** A trajectory's samples as CSV (as io::trajectory_to_csv), one row each after the header line, "\n" line ends. */
export function trajectoryToCsv(trajectory) {
  const f = formatNumber;
  const lines = [TRAJECTORY_CSV_HEADER];
  for (const x of (trajectory && trajectory.samples) || []) {
    const wheels = x.wheels.flatMap((w) => [f(w.angle), f(w.rate), f(w.speed)]);
    lines.push([f(x.t), f(x.x), f(x.y), f(x.theta), x.mode, String(x.direction), x.phase, String(x.segment), f(x.s), f(x.v), f(x.a),
      f(x.vx), f(x.vy), f(x.omega), ...wheels].join(','));
  }
  return lines.join('\n') + '\n';
}

export function download(name, data, type) {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

/** Asks for a .json file; resolves with its text (or null when nothing was chosen). */
export function pickFile(accept = '.json,application/json') {
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = accept;
    input.addEventListener('change', async () => resolve(input.files[0] ? await input.files[0].text() : null));
    input.click();
  });
}
