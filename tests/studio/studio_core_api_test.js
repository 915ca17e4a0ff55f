// The StiffisCore API (hostsim/studio/wasm/studio_core.js) under node, call by call: what the
// page relies on beyond the numbers (wasm_bit_identity.js has those). Edits are refused with
// the validator's message at the construct and change nothing; write() is `stiffis convert`'s
// text byte for byte; the lint names the rules and kinds the page marks; errors throw.
// usage: node studio_core_api_test.js STUDIO_DIR STIFFIS RULES_DIR TMP_DIR
// Exit 0 when every check holds (each failure printed), 77 without the wasm build.
'use strict';
// readme-tests: studio-core-api
const fs = require('fs');
const path = require('path');
const {execFileSync} = require('child_process');

const [studioDir, stiffis, rulesDir, tmpDir] = process.argv.slice(2);
if (!fs.existsSync(path.join(studioDir, 'stiffis_core.wasm'))) {
  console.log('no ' + path.join(studioDir, 'stiffis_core.wasm') + ': the wasm preset is not built');
  process.exit(77);
}
const StiffisCore = require(path.join(path.resolve(studioDir), 'studio_core.js'));

let failures = 0;
let checks = 0;
function check(condition, what) {
  ++checks;
  if (!condition) {
    ++failures;
    console.log('FAIL: ' + what);
  }
}
function throws(f, pattern, what) {
  try {
    f();
  } catch (e) {
    check(e instanceof StiffisCore.StiffisCoreError || e instanceof TypeError, what + ': ' + e.name);
    check(pattern.test(e.message), what + ': message ' + JSON.stringify(e.message));
    return;
  }
  check(false, what + ': did not throw');
}

(async () => {
  const core = await StiffisCore.create();
  throws(() => core.model(), /no system loaded/, 'model() before any load');
  const fclPath = path.join(rulesDir, 'ur5e_stability.fcl');
  const fcl = fs.readFileSync(fclPath, 'utf8');

  // A malformed file: the loader's diagnostic where `stiffis check` puts it, nothing adopted.
  const broken = fcl.replace('stiffness IS high AND deformation IS low AND damping IS low',
                             'stiffness IS hihg AND deformation IS low AND damping IS low');
  const brokenPath = path.join(tmpDir, 'studio_core_api_broken.fcl');
  fs.writeFileSync(brokenPath, broken);
  let native = '';
  try {
    execFileSync(stiffis, ['check', brokenPath], {encoding: 'utf8', stdio: 'pipe'});
  } catch (e) {
    native = e.stdout;
  }
  const where = /:(\d+):(\d+): error: (.*)/.exec(native);
  const bad = core.load(broken);
  check(!bad.ok && bad.model === null && bad.diagnostics.length === 1, 'a malformed text is refused');
  check(where && bad.diagnostics[0].line === Number(where[1]) &&
            bad.diagnostics[0].column === Number(where[2]) && bad.diagnostics[0].message === where[3] &&
            bad.diagnostics[0].severity === 'error',
        'its diagnostic is check\'s: ' + JSON.stringify(bad.diagnostics[0]) + ' vs ' + native);
  throws(() => core.model(), /no system loaded/, 'a refused load adopts nothing');

  const r = core.load(fcl);
  check(r.ok && r.format === 'fcl' && r.diagnostics.length === 0, 'the shipped file loads clean');
  const m = r.model;
  check(m.name === 'ur5e_stability' && m.inputs.length === 3 && m.outputs.length === 1 &&
            m.rules.length === 27, 'the model: 3 inputs, 1 output, 27 rules');
  check(m.grid.isGrid && m.grid.dims.join() === '3,3,3', 'the shipped rules are a 3x3x3 grid');
  check(m.inputs[0].terms[0].shape === 'gaussian' && m.inputs[0].terms[0].params.join() === '0,271.78',
        'a gaussian term: mean, sigma');
  check(m.outputs[0].terms[1].shape === 'triangle' && m.outputs[0].samples === 101 &&
            m.outputs[0].defuzzifier === 'centroid', 'the output: triangles, 101 samples, centroid');
  const mhm = m.rules.find((rule) => rule.inputs.join() === '1,2,1');
  check(mhm && mhm.number === 17 && mhm.output === 0 && /IF stiffness IS medium AND deformation IS high/.test(mhm.text),
        'rule MHM is rule 17, concluding less');
  check(JSON.stringify(core.model()) === JSON.stringify(m), 'model() is what load() gave');
  const fis = core.load(fs.readFileSync(path.join(rulesDir, 'ur5e_stability.fis'), 'utf8'));
  check(fis.ok && fis.format === 'fis' && fis.model.rules.length === 27, 'the .fis twin, detected by content');
  const printed = core.load(fs.readFileSync(path.join(rulesDir, 'ur5e_stability_as_printed.fcl'), 'utf8'));
  check(printed.ok && !printed.model.grid.isGrid && printed.model.grid.dims.length === 0,
        'the as-printed rules are no grid');
  check(printed.diagnostics.some((d) => d.severity === 'warning' && /\[contradiction\]/.test(d.message)),
        'load() reports check\'s warnings');
  core.load(fcl);

  // The lint: a conclusion against the trends is named on both rules.
  const trends = 'stability:+stiffness,-deformation,-damping';
  check(core.lint(trends).length === 0, 'the shipped rules have no finding');
  const edit = core.setRuleOutput(mhm.index, 2);
  check(edit.ok && edit.diagnostics.length === 0, 'rule MHM -> high is accepted');
  check(core.model().rules[mhm.index].output === 2, 'and is in the model');
  const findings = core.lint(trends);
  check(findings.length > 0 && findings.every((f) => f.kind === 'trend' && f.rules.includes(mhm.index) && f.line > 0),
        'it breaks trends, each finding naming rule MHM: ' + JSON.stringify(findings));
  check(core.lint('').length === 0, 'without trends it is clean');
  throws(() => core.lint('stability:+nope'), /no input named 'nope'/, 'a bad trends spec');
  check(!core.setRuleOutput(mhm.index, 3).ok, 'a term the output does not have is refused');
  check(!core.setRuleOutput(99, 0).ok, 'a rule that does not exist is refused');
  core.setRuleOutput(mhm.index, 0);

  // Term edits go through the validator; a refused one changes nothing.
  const before = core.evaluate([700, 0.02, 0.04]).outputs[0];
  const refused = core.setTermParams('output', 0, 1, [20, 10, 30]);  // a > b
  check(!refused.ok && refused.diagnostics[0].line === m.outputs[0].terms[1].line,
        'a triangle out of order is refused at its term: ' + JSON.stringify(refused.diagnostics));
  check(core.evaluate([700, 0.02, 0.04]).outputs[0] === before, 'and changes nothing');
  check(!core.setTermParams('output', 0, 1, [1, 2]).ok, 'the wrong number of parameters is refused');
  throws(() => core.setTermParams('neither', 0, 0, [1]), /varKind/, 'an unknown variable kind');
  check(core.setTermParams('output', 0, 1, [3.29349, 17, 29.35261]).ok, 'a moved vertex is accepted');
  check(core.evaluate([700, 0.02, 0.04]).outputs[0] !== before, 'and changes the answer');
  check(!core.setRange('input', 0, 5, 5).ok, 'an empty range is refused');
  check(!core.setSamples(0, 1).ok && !core.setSamples(0, 2.5).ok && !core.setSamples(0, 10002).ok,
        'sample counts outside 2..10001 or not whole are refused');
  check(core.setSamples(0, 201).ok && core.model().outputs[0].samples === 201, 'a sample count');

  // write() is `stiffis convert`'s text for the same system, byte for byte.
  core.load(fcl);
  for (const format of ['fcl', 'fis']) {
    const out = path.join(tmpDir, 'studio_core_api_converted.' + format);
    execFileSync(stiffis, ['convert', fclPath, out], {stdio: 'ignore'});
    check(core.write(format) === fs.readFileSync(out, 'utf8'), 'write(' + format + ') is convert\'s');
  }
  throws(() => core.write('xml'), /format/, 'an unknown format');

  // Evaluation: the explanation's shape; errors throw.
  const e = core.evaluate([1200, 0.04, 0.05]);
  check(e.explain.memberships.length === 3 && e.explain.memberships[0].length === 3 &&
            e.explain.rules.length === 27 && e.explain.aggregated[0].x.length === 101 &&
            e.explain.aggregated[0].y.length === 101, 'evaluate() explains memberships, rules, the set');
  check(e.explain.sampledCentroid[0] === e.outputs[0] && e.explain.exactCentroid[0] !== e.outputs[0],
        'the sampled centroid is the output (COG, 101 points), the exact one differs');
  const peak = Math.max(...e.explain.aggregated[0].y);
  const strongest = Math.max(...e.explain.rules.map((x) => x.strength));
  check(Math.abs(peak - strongest) < 0.02, 'the set reaches about the strongest rule (min/max): ' + peak + ' ' + strongest);
  throws(() => core.evaluate([1, 2]), /3 inputs/, 'the wrong number of inputs');
  throws(() => core.evaluate([NaN, 0.04, 0.05]), /not a finite/, 'an input that is not a number');
  const many = core.evaluateMany(Float64Array.from([1200, 0.04, 0.05, NaN, 0, 0]), 2);
  check(many[0] === e.outputs[0] && Number.isNaN(many[1]), 'evaluateMany: a value, then NaN for a NaN row');
  throws(() => core.evaluateMany(new Float64Array(5), 2), /need 6/, 'evaluateMany with too few numbers');
  const s = core.surface(0, 0, 2, [0, 0.03, 0], 5, 3);
  check(s.x.length === 5 && s.y.length === 3 && s.z.length === 15 && s.x[4] === 1600 && s.y[0] === 0.027,
        'surface(): the grid over the ranges, ends included');
  throws(() => core.surface(0, 1, 1, [0, 0, 0], 5, 5), /two different inputs/, 'a surface over one input');
  throws(() => core.surface(0, 0, 1, [0, 0, 0], 1000, 1000), /at most/, 'a surface too large');

  // The kernel: presets, robot files, errors; the FIS inputs of the shipped bindings.
  const postures = core.studyPostures();
  check(postures.length === 5 && postures[1].name === 'posture 2' && postures[1].qDeg[2] === 7.5,
        'the study\'s postures, posture 2 with q3 = +7.5');
  const k = core.kernel('ur5e', postures[2].qDeg);
  check(k.fisInputs.length === 3 && k.fisInputs[0] === k.workingStiffnessNPerMm &&
            k.fisInputs[1] === k.deflectionMm && k.fisInputs[2] === 0.05 && !k.nearSingular,
        'posture 3: stiffness, deformation and the default damping feed the rules');
  check(k.fisOutputs.length === 1 && k.fisOutputs[0] === core.evaluate(k.fisInputs).outputs[0],
        'and the rules\' answer is evaluate()\'s for them');
  check(core.kernel('ur5e', postures[0].qDeg).nearSingular, 'posture 1 is near-singular');
  const heavier = core.kernel('ur5e', postures[2].qDeg, [0, -100, 0], 0.03);
  check(Math.abs(heavier.deflectionMm / k.deflectionMm - 2) < 1e-12 && heavier.fisInputs[2] === 0.03,
        'twice the load, twice the deflection; the damping given');
  const robotFile = fs.readFileSync(path.join(rulesDir, 'robots', 'ur5e.robot'), 'utf8');
  const fromFile = core.kernel(robotFile, postures[2].qDeg);
  check(Math.abs(fromFile.deflectionMm / k.deflectionMm - 1) < 1e-9, 'the ur5e robot file gives the preset\'s kernel');
  throws(() => core.kernel('ur6', postures[2].qDeg), /preset/, 'an unknown robot');
  throws(() => core.kernel('ur5e', [0, 0, 0, 0, 0, 1e6]), /limits/, 'an angle out of limits');
  throws(() => core.kernel('ur5e', [0, 0, 0]), /6 angles/, 'too few angles');

  // Mutated rule texts (a fixed sequence of cuts, insertions and digit swaps) never abort the
  // core: each is loaded or refused, and a loaded one evaluates, lints and writes.
  let state = 1n;
  const next = () => {
    state = (state * 0x5DEECE66Dn + 0xBn) & ((1n << 48n) - 1n);
    return Number(state) / 2 ** 48;
  };
  const twins = [fcl, fs.readFileSync(path.join(rulesDir, 'ur5e_stability.fis'), 'utf8')];
  let loaded = 0;
  for (let i = 0; i < 600; ++i) {  // readme-tests: studio-core-api 600
    const text = twins[i % 2].split('');
    for (let e = 1 + Math.floor(next() * 5); e > 0; --e) {
      const at = Math.floor(next() * text.length);
      const op = next();
      if (op < 0.4) text.splice(at, 1 + Math.floor(next() * 20));
      else if (op < 0.7) text.splice(at, 0, String.fromCharCode(32 + Math.floor(next() * 95)));
      else text[at] = '0123456789.-eE;:()[]'.charAt(Math.floor(next() * 20));
    }
    try {
      const mutated = core.load(text.join(''));
      if (!mutated.ok) continue;
      ++loaded;
      core.evaluate(mutated.model.inputs.map((v) => (v.min + v.max) / 2));
      core.lint('');
      core.write('fcl');
    } catch (e) {
      check(false, 'mutated text ' + i + ' threw ' + e);
      break;
    }
  }
  check(loaded > 0, 'some mutated texts still load (' + loaded + ' of 600)');

  console.log(checks + ' checks, ' + failures + ' failed');
  process.exit(failures === 0 ? 0 : 1);
})().catch((e) => {
  console.log('error: ' + (e.stack || e));
  process.exit(1);
});
