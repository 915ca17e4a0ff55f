// Line diff of two texts by longest common subsequence (O(n m) time and memory, fine for rule
// files of a few hundred lines), as unified-diff hunks with `context` lines around each change.
'use strict';
window.Studio = window.Studio || {};

Studio.lineDiff = function(before, after, context) {
  const a = before.split('\n'), b = after.split('\n');
  const n = a.length, m = b.length;
  // Common prefix and suffix first: an edit usually touches a few lines of a long file.
  let start = 0;
  while (start < n && start < m && a[start] === b[start]) start++;
  let endA = n, endB = m;
  while (endA > start && endB > start && a[endA - 1] === b[endB - 1]) {
    endA--;
    endB--;
  }
  const rows = endA - start, cols = endB - start;
  const lcs = new Array(rows + 1);
  for (let i = 0; i <= rows; i++) lcs[i] = new Uint32Array(cols + 1);
  for (let i = rows - 1; i >= 0; i--)
    for (let j = cols - 1; j >= 0; j--)
      lcs[i][j] = a[start + i] === b[start + j] ? lcs[i + 1][j + 1] + 1 :
                                                  Math.max(lcs[i + 1][j], lcs[i][j + 1]);
  const ops = [];  // {op: ' ' | '-' | '+', text, lineA, lineB} (1-based line numbers)
  for (let i = 0; i < start; i++) ops.push({op: ' ', text: a[i], lineA: i + 1, lineB: i + 1});
  let i = 0, j = 0;
  while (i < rows || j < cols) {
    if (i < rows && j < cols && a[start + i] === b[start + j]) {
      ops.push({op: ' ', text: a[start + i], lineA: start + i + 1, lineB: start + j + 1});
      i++;
      j++;
    } else if (i < rows && (j === cols || lcs[i + 1][j] >= lcs[i][j + 1])) {
      // Removals before additions on a tie, as diff -u prints a changed line.
      ops.push({op: '-', text: a[start + i], lineA: start + i + 1});
      i++;
    } else {
      ops.push({op: '+', text: b[start + j], lineB: start + j + 1});
      j++;
    }
  }
  for (let k = 0; k < n - endA; k++)
    ops.push({op: ' ', text: a[endA + k], lineA: endA + k + 1, lineB: endB + k + 1});

  const hunks = [];
  let added = 0, removed = 0;
  for (let k = 0; k < ops.length; k++) {
    if (ops[k].op === ' ') continue;
    const from = Math.max(0, k - context);
    let to = k;
    while (to < ops.length &&
           (ops[to].op !== ' ' || ops.slice(to, to + 2 * context + 1).some((o) => o.op !== ' ')))
      to++;
    to = Math.min(ops.length, to + context);
    const lines = ops.slice(from, to);
    for (const o of lines) {
      if (o.op === '+')
        added++;
      else if (o.op === '-')
        removed++;
    }
    const first = lines.find((o) => o.lineA) || {}, firstB = lines.find((o) => o.lineB) || {};
    hunks.push({startA: first.lineA || 0, startB: firstB.lineB || 0, lines});
    k = to - 1;
  }
  return {hunks, added, removed};
};
