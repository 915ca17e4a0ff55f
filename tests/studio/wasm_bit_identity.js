// The studio's WebAssembly core gives the native CLI's numbers to the last bit, compared as the
// hex of the doubles (no tolerance: the page claims to run the controller's engine, so any
// difference is a bug, e.g. a fused multiply-add or another libm):
//   - 500 fixed inputs of the shipped rules through core.evaluateMany() vs `stiffis eval` over
//     CSV, for the .fcl file and its .fis twin;
//   - core.evaluate()'s outputs, and its exact-centroid line vs `stiffis eval --exact`, on 60;
//   - core.surface() vs `stiffis surface --out X.csv` (41 x 41, x fastest);
//   - core.kernel() for the study's five postures vs `stiffis stiffness --robot ur5e --degrees`,
//     the one comparison with a tolerance, relative 1e-12 (measured: at most 7e-14): the kernel
//     is Eigen, whose SSE2 kernels on x86-64 add products in another order than its scalar code,
//     which the wasm build runs (Eigen 3.4 has no WebAssembly SIMD path and its SSE path has x86
//     asm), and its eigenvalues take acos/cos from musl instead of glibc. Checked: a native
//     build with -DEIGEN_DONT_VECTORIZE gave the wasm bits for 19 of the 20 values tried.
// usage: node wasm_bit_identity.js STUDIO_DIR STIFFIS RULES_DIR TMP_DIR
// Exit 0 all identical, 1 a difference (each printed), 77 no wasm build in STUDIO_DIR (CTest
// reports the test skipped: build it with `cmake --preset wasm && cmake --build --preset wasm`).
'use strict';
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');

const [studioDir, stiffis, rulesDir, tmpDir] = process.argv.slice(2);
if (!fs.existsSync(path.join(studioDir, 'stiffis_core.wasm'))) {
  console.log('no ' + path.join(studioDir, 'stiffis_core.wasm') + ': the wasm preset is not built');
  process.exit(77);
}
const StiffisCore = require(path.join(path.resolve(studioDir), 'studio_core.js'));

const bits = new BigUint64Array(1);
const view = new Float64Array(bits.buffer);
function hex(x) {
  view[0] = x;
  return '0x' + bits[0].toString(16).padStart(16, '0');
}

let failures = 0;
let compared = 0;
function same(what, wasm, native) {
  ++compared;
  if (hex(wasm) === hex(native)) return;
  if (++failures <= 20) console.log(what + ': wasm ' + wasm + ' (' + hex(wasm) + ') native ' + native + ' (' + hex(native) + ')');
}

let worst = 0;
function close(what, wasm, native) {
  ++compared;
  const relative = Math.abs(wasm - native) / Math.max(Math.abs(native), Number.MIN_VALUE);
  worst = Math.max(worst, relative);
  if (relative <= 1e-12) return;  // readme-tests: studio-core-wasm 1e-12
  if (++failures <= 20) console.log(what + ': wasm ' + wasm + ' native ' + native + ' (relative ' + relative + ')');
}

function run(args, input) {
  return execFileSync(stiffis, args, {input, encoding: 'utf8', maxBuffer: 64 << 20});
}

// Deterministic inputs over each range: its ends and quarters in every combination (125), then
// points just outside (clamped: 24), then a fixed linear congruential sequence for the rest.
function inputs(model, count) {
  const ranges = model.inputs.map((v) => [v.min, v.max]);
  const rows = [];
  const fractions = [0, 0.25, 0.5, 0.75, 1];
  const at = (r, f) => (f === 1 ? r[1] : r[0] + (r[1] - r[0]) * f);
  const grid = (k, row) => {
    if (k === ranges.length) return rows.push(row.slice());
    for (const f of fractions) grid(k + 1, row.concat([at(ranges[k], f)]));
  };
  grid(0, []);
  for (let i = 0; i < 24; ++i) {
    rows.push(ranges.map((r, k) => {
      const span = r[1] - r[0];
      return ((i >> k) & 1) ? r[1] + span * 0.01 * (1 + i) : r[0] - span * 0.01 * (1 + i);
    }));
  }
  let state = 12345n;
  const next = () => {  // 48-bit LCG (drand48's constants), the same on every run
    state = (state * 0x5DEECE66Dn + 0xBn) & ((1n << 48n) - 1n);
    return Number(state) / 2 ** 48;
  };
  while (rows.length < count) rows.push(ranges.map((r) => r[0] + (r[1] - r[0]) * next()));
  return rows.slice(0, count);
}

function csvColumn(text, name) {
  const lines = text.trim().split('\n');
  const column = lines[0].split(',').indexOf(name);
  if (column < 0) throw new Error('no column ' + name + ' in ' + lines[0]);
  return lines.slice(1).map((l) => Number(l.split(',')[column]));
}

(async () => {
  const core = await StiffisCore.create();
  for (const file of ['ur5e_stability.fcl', 'ur5e_stability.fis']) {
    const rulePath = path.join(rulesDir, file);
    const loaded = core.load(fs.readFileSync(rulePath, 'utf8'), file);
    if (!loaded.ok) throw new Error(file + ': ' + JSON.stringify(loaded.diagnostics));
    const model = loaded.model;
    const names = model.inputs.map((v) => v.name);
    const out = model.outputs[0].name;
    const rows = inputs(model, 500);  // readme-tests: studio-core-wasm 500
    // String(x) is the shortest text that reads back to x: the CLI parses the same doubles.
    const csv = names.join(',') + '\n' + rows.map((r) => r.map(String).join(',')).join('\n') + '\n';
    const native = csvColumn(run(['eval', rulePath], csv), out);
    const wasm = core.evaluateMany(Float64Array.from(rows.flat()), rows.length);
    rows.forEach((r, i) => same(file + ' eval row ' + i + ' (' + r.join(', ') + ')', wasm[i], native[i]));
    const some = rows.filter((_, i) => i % 9 === 0);
    const exact = csvColumn(run(['eval', rulePath, '--exact'],
                                names.join(',') + '\n' + some.map((r) => r.map(String).join(',')).join('\n') + '\n'),
                            out);
    some.forEach((r, i) => {
      const e = core.evaluate(r);
      same(file + ' evaluate() row ' + 9 * i, e.outputs[0], native[9 * i]);
      same(file + ' exactCentroid row ' + 9 * i, e.explain.exactCentroid[0], exact[i]);
    });
    if (some.length < 50) throw new Error('too few rows checked');
  }

  // The surface of `stiffis surface`, the third input at the middle of its range (its default).
  const fcl = path.join(rulesDir, 'ur5e_stability.fcl');
  const model = core.load(fs.readFileSync(fcl, 'utf8')).model;
  const surfaceCsv = path.join(tmpDir, 'wasm_bit_identity_surface.csv');
  run(['surface', fcl, '--x', model.inputs[0].name, '--y', model.inputs[1].name, '--grid', '41',
       '--out', surfaceCsv]);
  const nativeZ = csvColumn(fs.readFileSync(surfaceCsv, 'utf8'), model.outputs[0].name);
  const mid = model.inputs.map((v) => (v.min + v.max) / 2);
  const s = core.surface(0, 0, 1, mid, 41, 41);  // readme-tests: studio-core-wasm 41
  if (nativeZ.length !== s.z.length) throw new Error('surface sizes ' + nativeZ.length + ' / ' + s.z.length);
  s.z.forEach((z, k) => same('surface point ' + k, z, nativeZ[k]));

  // The kernel for the study's postures.
  const postures = core.studyPostures();
  if (postures.length !== 5) throw new Error('studyPostures() gave ' + postures.length);
  const header = 'q1,q2,q3,q4,q5,q6\n';
  const kernelCsv = run(['stiffness', '--robot', 'ur5e', '--degrees'],
                        header + postures.map((p) => p.qDeg.map(String).join(',')).join('\n') + '\n');
  const columns = {deflectionMm: 'deflection_mm', workingStiffnessNPerMm: 'working_stiffness_n_per_mm',
                   normalStiffnessNPerMm: 'normal_stiffness_n_per_mm', minStiffnessNPerMm: 'min_stiffness_n_per_mm',
                   maxStiffnessNPerMm: 'max_stiffness_n_per_mm', conditionNumber: 'condition_number',
                   manipulability: 'manipulability_m3'};
  for (const [key, column] of Object.entries(columns)) {
    const native = csvColumn(kernelCsv, column);
    postures.forEach((p, i) => close(p.name + ' ' + key, core.kernel('ur5e', p.qDeg)[key], native[i]));
  }

  console.log(compared + ' doubles compared (35 kernel values within 1e-12, worst ' +
              worst.toExponential(2) + '), ' + failures + ' different');
  process.exit(failures === 0 ? 0 : 1);
})().catch((e) => {
  console.log('error: ' + (e.stack || e));
  process.exit(1);
});
