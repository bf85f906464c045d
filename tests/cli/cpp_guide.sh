#!/usr/bin/env bash
# docs/cpp-api.md and README.md quote only code that CI compiles and runs: every ```cpp block in them must be, verbatim (after
# removing the indentation its lines share), a marked region of some examples/*.cpp file,
#   // [snippet:NAME]
#   …
#   // [end-snippet]
# and every marked region must be quoted in one of them. On failure it names the block that is out of date (with the
# nearest region and the first line that differs) or the region that is not quoted.
# Usage: cpp_guide.sh QUADSTEER_BINARY SOURCE_DIR (the binary is not used)
set -euo pipefail
SRC="$(cd "${2:-.}" && pwd)"

node - "$SRC" <<'JS'
const fs = require("fs");
const path = require("path");
const src = process.argv[2];
const guideNames = ["docs/cpp-api.md", "README.md"];
const problems = [];

/** The lines with the indentation shared by the non-blank ones removed (blank lines become empty). */
function dedent(lines) {
  const indents = lines.filter((l) => l.trim() !== "").map((l) => l.match(/^[ \t]*/)[0].length);
  const common = indents.length ? Math.min(...indents) : 0;
  return lines.map((l) => (l.trim() === "" ? "" : l.slice(common)));
}

// ---- the marked regions of examples/*.cpp ----------------------------------------------------------------------
const regions = [];  // {name, file, line, text, lines, used}
const exampleDir = path.join(src, "examples");
const sources = fs.readdirSync(exampleDir).filter((f) => f.endsWith(".cpp")).sort();
for (const f of sources) {
  const file = "examples/" + f;
  const lines = fs.readFileSync(path.join(exampleDir, f), "utf8").split("\n");
  let open = null;
  lines.forEach((l, i) => {
    const start = l.match(/^\s*\/\/ \[snippet:([A-Za-z0-9_-]+)\]\s*$/);
    const end = /^\s*\/\/ \[end-snippet\]\s*$/.test(l);
    if (start) {
      if (open) problems.push(`${file}:${i + 1}: [snippet:${start[1]}] inside [snippet:${open.name}] (line ${open.line})`);
      open = {name: start[1], file, line: i + 1, body: []};
    } else if (end) {
      if (!open) {
        problems.push(`${file}:${i + 1}: [end-snippet] without a [snippet:NAME] before it`);
        return;
      }
      const body = dedent(open.body);
      const clash = regions.find((r) => r.name === open.name);
      if (clash) problems.push(`${file}:${open.line}: [snippet:${open.name}] is also in ${clash.file}:${clash.line}`);
      if (body.every((b) => b === "")) problems.push(`${file}:${open.line}: [snippet:${open.name}] is empty`);
      regions.push({name: open.name, file, line: open.line, lines: body, text: body.join("\n"), used: false});
      open = null;
    } else if (/\[(snippet:|end-snippet)/.test(l)) {
      problems.push(`${file}:${i + 1}: malformed snippet marker (expected "// [snippet:NAME]" or "// [end-snippet]" alone on the line)`);
    } else if (open) {
      open.body.push(l);
    }
  });
  if (open) problems.push(`${file}:${open.line}: [snippet:${open.name}] has no [end-snippet]`);
}

// ---- the ```cpp blocks of the guide and the README -----------------------------------------------------------------
const blocks = [];  // {guideName, line, lines, text}
for (const guideName of guideNames) {
const guidePath = path.join(src, guideName);
if (!fs.existsSync(guidePath)) {
  console.error(`FAIL: ${guideName} is missing`);
  process.exit(1);
}
const guide = fs.readFileSync(guidePath, "utf8").split("\n");
const before = blocks.length;
for (let i = 0; i < guide.length; ++i) {
  const fence = guide[i].match(/^(\s*)(`{3,}|~{3,})\s*([A-Za-z0-9+_-]*)/);
  if (!fence) continue;
  const close = new RegExp("^\\s*" + fence[2][0] + "{" + fence[2].length + ",}\\s*$");
  let j = i + 1;
  while (j < guide.length && !close.test(guide[j])) ++j;
  if (j === guide.length) problems.push(`${guideName}:${i + 1}: code block is never closed`);
  const lang = fence[3].toLowerCase();
  if (lang === "cpp" || lang === "c++" || lang === "cxx") {
    const body = dedent(guide.slice(i + 1, j));
    blocks.push({guideName, line: i + 1, lines: body, text: body.join("\n")});
  }
  i = j;
}
if (blocks.length === before) problems.push(`${guideName}: no \`\`\`cpp blocks`);
}

/** How many lines of `a` appear, in order, in `b` (longest common subsequence): the nearest region to a block. */
function common(a, b) {
  const row = new Array(b.length + 1).fill(0);
  for (const x of a) {
    let diagonal = 0;
    for (let k = 1; k <= b.length; ++k) {
      const up = row[k];
      row[k] = x === b[k - 1] ? diagonal + 1 : Math.max(row[k], row[k - 1]);
      diagonal = up;
    }
  }
  return row[b.length];
}

for (const block of blocks) {
  const match = regions.find((r) => r.text === block.text);
  if (match) {
    match.used = true;
    continue;
  }
  let nearest = null, best = -1;
  for (const r of regions) {
    const score = common(block.lines, r.lines);
    if (score > best) [nearest, best] = [r, score];
  }
  let message = `${block.guideName}:${block.line}: this \`\`\`cpp block is not a snippet region of examples/*.cpp (out of date?)`;
  if (nearest && best > 0) {
    let k = 0;
    while (k < block.lines.length && k < nearest.lines.length && block.lines[k] === nearest.lines[k]) ++k;
    message += `\n  nearest: ${nearest.file}:${nearest.line} [snippet:${nearest.name}], first difference at its line ${k + 1}:` +
               `\n    guide:   ${k < block.lines.length ? JSON.stringify(block.lines[k]) : "(block ends)"}` +
               `\n    example: ${k < nearest.lines.length ? JSON.stringify(nearest.lines[k]) : "(region ends)"}`;
  }
  problems.push(message);
}
for (const r of regions)
  if (!r.used) problems.push(`${r.file}:${r.line}: [snippet:${r.name}] is not quoted in ${guideNames.join(" or ")}`);

if (problems.length) {
  for (const p of problems) console.error("FAIL: " + p);
  process.exit(1);
}
console.log(`ok: ${blocks.length} cpp blocks in ${guideNames.join(" and ")}, ${regions.length} snippet regions in ${sources.length} examples`);
JS
