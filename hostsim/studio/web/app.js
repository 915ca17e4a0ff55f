// The studio page: holds the loaded text, the engine (the same core as the controller, built to
// WebAssembly) and the inputs, and tells each panel when to redraw. Every number the panels
// show comes from the engine; a structural edit goes to the engine and the text is rewritten
// from it, a text edit is loaded into it.
'use strict';
window.Studio = window.Studio || {};

(function() {
const served = location.protocol === 'http:' || location.protocol === 'https:';
const state = {
  core: null,
  servedName: null,
  fileName: 'rules.fcl',
  format: 'fcl',
  diskText: '',
  diskRewritten: {fcl: null, fis: null},
  text: '',
  model: null,
  inputs: [],
  markers: []
};
// Measured, never asserted: the browser test prints these.
Studio.perf = {
  coreReadyMs: NaN,
  firstRenderMs: NaN,
  redrawMs: []
};
Studio.state = state;

const $ = (id) => document.getElementById(id);
function status(message) { $('status').textContent = message; }
const formatOf = (name) => (/\.fis$/i.test(name) ? 'fis' : 'fcl');

function refused(diagnostics) {
  status(
      (diagnostics || [])
          .map((d) => `${d.line ? d.line + ':' + d.column + ': ' : ''}${d.severity}: ${d.message}`)
          .join('; ') ||
      'refused');
}

function midInputs(model) { return model.inputs.map((v) => (v.min + v.max) / 2); }

function loadText(name, text) {
  state.fileName = name;
  state.format = formatOf(name);
  $('file-format').value = state.format;
  $('file-name').textContent = name;
  state.diskText = text;
  state.diskRewritten = {fcl: null, fis: null};
  applyText(text);
  $('source-text').value = text;
  if (state.model) {
    state.diskRewritten = rewritten();
    renderDiff();
  }
}

// The current system as the writer prints it, in both formats (null: one .fis cannot hold).
function rewritten() { return {fcl: written('fcl', true), fis: written('fis', true)}; }

// Load a text into the engine; a text that does not load leaves no model (the panels empty)
// and its diagnostics shown at line:column.
function applyText(text) {
  state.text = text;
  const r = state.core.load(text, state.fileName);
  // A text that loads has its lint warnings in the diagnostics too: the lint list shows them.
  Studio.rulesPanel.showDiagnostics(state.fileName, text, r.ok ? [] : r.diagnostics);
  const before = state.model;
  state.model = r.ok ? state.core.model() : null;
  if (state.model && (!before || before.inputs.length !== state.model.inputs.length))
    state.inputs = midInputs(state.model);
  status(
      r.ok ? `${state.fileName}: loaded` :
             `${state.fileName}: does not load (${r.diagnostics.length} diagnostics)`);
  renderAll();
}

// The current system's text in `format`, or null with the writer's reason in the status unless
// `quiet` (.fis cannot hold everything FCL can).
function written(format, quiet) {
  try {
    return state.core.write(format);
  } catch (e) {
    if (!quiet) status(`cannot write ${format}: ${e.message || e}`);
    return null;
  }
}

// After an edit the engine accepted: the model and the text from the engine.
function edited() {
  state.model = state.core.model();
  const text = written(state.format);
  if (text !== null) {
    state.text = text;
    $('source-text').value = text;
  }
  renderAll();
}

function lint() {
  if (!state.model) {
    Studio.rulesPanel.showLint(null, []);
    return;
  }
  // A trends text the lint refuses (mid-typing, or naming no variable) is reported, and the
  // other checks still run without it.
  let findings, trendsError = '';
  try {
    findings = state.core.lint($('trends-spec').value.trim());
  } catch (e) {
    trendsError = e.message || String(e);
    findings = state.core.lint('');
  }
  Studio.rulesPanel.showLint(state.model, findings, trendsError);
  Studio.mfEditor.showLint(findings);
}

// Kernel inputs the current rules can take: one number per input (null: an input the shipped
// config binds to no kernel quantity).
function bound(fisInputs) {
  return state.model && fisInputs && fisInputs.length === state.model.inputs.length &&
      fisInputs.every((x) => typeof x === 'number');
}

// The kernel for angles in degrees, or null with the core's reason (a robot file that does not
// load, a load that is not three numbers) in the status.
function kernel(qDeg) {
  try {
    return state.core.kernel(Studio.posturePanel.robot(), qDeg, Studio.posturePanel.load());
  } catch (e) {
    status(`posture: ${e.message || e}`);
    return null;
  }
}

function studyMarkers() {
  state.markers = [];
  if (!state.model) return;
  Studio.posturePanel.postures().forEach((p, i) => {
    const k = kernel(p.qDeg);
    if (k && bound(k.fisInputs)) state.markers.push({label: String(i + 1), inputs: k.fisInputs});
  });
}

function posture() {
  const k = kernel(Studio.posturePanel.angles());
  Studio.posturePanel.show(k, state.model);
  state.postureInputs = k && bound(k.fisInputs) ? k.fisInputs : null;
}

// What a slider move redraws: the rule viewer and the surface (timed for Studio.perf).
function redrawLive() {
  const t0 = performance.now();
  if (state.model) {
    const e = state.core.evaluate(state.inputs);
    Studio.ruleViewer.render(state.model, state.inputs, e.explain);
  } else {
    Studio.ruleViewer.render(null);
  }
  const markers = state.markers.slice();
  if (state.postureInputs) markers.push({label: 'q', inputs: state.postureInputs, current: true});
  Studio.surfaceView.render(state.model, state.inputs, markers);
  const dt = performance.now() - t0;
  Studio.perf.redrawMs.push(dt);
  if (Studio.perf.redrawMs.length > 1000) Studio.perf.redrawMs.shift();
  return dt;
}

function renderAll() {
  Studio.rulesPanel.render(state.model);
  Studio.mfEditor.render(state.model);
  lint();
  studyMarkers();
  posture();
  redrawLive();
  renderDiff();
}

function renderDiff() {
  // Save writes the served file, so only its own text in its own format; anything else downloads.
  const canSave = served && state.fileName === state.servedName;
  Studio.diffPanel.render(
      state.fileName, state.diskText, state.diskRewritten[state.format], state.text, canSave);
}

// While a vertex is dragged the engine takes each move; the other panels follow at most once
// a frame, the lint and the diff when the drag ends.
let frame = 0;
function followDrag() {
  if (frame) return;
  frame = requestAnimationFrame(() => {
    frame = 0;
    state.model = state.core.model();
    Studio.mfEditor.render(state.model);
    redrawLive();
  });
}

function termParams(kind, varIndex, termIndex, params, final) {
  const r = state.core.setTermParams(kind, varIndex, termIndex, params);
  if (r.ok) {
    if (final)
      edited();
    else
      followDrag();
  }
  return r;
}

async function save() {
  const body = state.text;
  let response;
  try {
    response = await fetch(
        'api/save', {method: 'POST', headers: {'Content-Type': 'text/plain; charset=utf-8'}, body});
  } catch (e) {
    Studio.diffPanel.showResult(false, `save failed: ${e.message || e}`);
    return;
  }
  // The server answers {ok, error, diagnostics}: its error is `stiffis check`'s message.
  const text = await response.text();
  let reply = text;
  try {
    reply = JSON.parse(text).error || text;
  } catch (e) {
    // not JSON (a proxy's page?): shown as it came
  }
  if (response.ok) {
    state.diskText = body;
    state.diskRewritten = rewritten();  // the engine holds the saved text's system
    Studio.diffPanel.showResult(true, `saved ${state.fileName}`);
    renderAll();
  } else {
    Studio.diffPanel.showResult(false, `not saved (HTTP ${response.status}): ${reply}`);
  }
}

async function initialFile() {
  if (!served) return null;
  const response = await fetch('api/file');
  if (!response.ok) throw new Error(`GET api/file: HTTP ${response.status}`);
  return response.json();  // {name, text, shipped}
}

function wire() {
  Studio.rulesPanel.init({
    onChoose: (rule, term, output) => {
      const r = state.core.setRuleOutput(rule, term, output);
      if (r.ok)
        edited();
      else {
        refused(r.diagnostics);
        renderAll();
      }
    },
    onSplit: () => {
      Studio.rulesPanel.render(state.model);
      lint();
    },
  });
  Studio.mfEditor.init({
    onTermParams: termParams,
    onRange: (kind, i, min, max) => {
      const r = state.core.setRange(kind, i, min, max);
      if (r.ok) edited();
      return r;
    },
    onSamples: (o, n) => {
      const r = state.core.setSamples(o, n);
      if (r.ok) edited();
      return r;
    },
    onRefused: refused,
  });
  const onInput = (i, v) => {
    state.inputs[i] = v;
    redrawLive();
  };
  Studio.ruleViewer.init({onInput});
  Studio.surfaceView.init({
    onInput,
    onAxes: () => redrawLive(),
    surface: (o, x, y, fixed, nx, ny) => state.core.surface(o, x, y, fixed, nx, ny),
  });
  Studio.posturePanel.init({
    onChange: () => {
      posture();
      redrawLive();
    },
    onRobot: () => {
      studyMarkers();
      posture();
      redrawLive();
    },
    onStatus: status,
    onUseAsInputs: () => {
      if (state.postureInputs) {
        state.inputs = state.postureInputs.slice();
        redrawLive();
      }
    },
  });
  Studio.diffPanel.init({onSave: save, onBase: renderDiff});
  $('trends-spec').addEventListener('input', lint);
  let typing = 0;
  $('source-text').addEventListener('input', () => {
    clearTimeout(typing);
    typing = setTimeout(() => applyText($('source-text').value), 300);
  });
  $('file-format').addEventListener('change', () => {
    const text = state.model ? written($('file-format').value) : state.text;
    if (text === null) {
      $('file-format').value = state.format;
      return;
    }
    state.format = $('file-format').value;
    state.text = text;
    $('source-text').value = text;
    const base = state.fileName.replace(/\.(fcl|fis)$/i, '');
    state.fileName = `${base}.${state.format}`;
    $('file-name').textContent = state.fileName;
    renderAll();
  });
  $('file-open').addEventListener('change', async () => {
    const f = $('file-open').files[0];
    if (f) loadText(f.name, await f.text());
  });
}

async function start() {
  wire();
  try {
    state.core = await StiffisCore.create();
  } catch (e) {
    status(`the engine did not start: ${e.message || e}`);
    return;
  }
  Studio.perf.coreReadyMs = performance.now();
  Studio.posturePanel.setPostures(state.core.studyPostures());
  try {
    const file = await initialFile();
    if (file) {
      // Without FILE the server serves the shipped rules and saves nothing (409): download then.
      if (!file.shipped) state.servedName = file.name;
      loadText(file.name, file.text);
    } else
      status('open a rule file (.fcl or .fis)');
  } catch (e) {
    status(`could not read the file: ${e.message || e}`);
  }
  Studio.perf.firstRenderMs = performance.now();
  document.body.dataset.ready = 'true';
}

window.addEventListener('DOMContentLoaded', start);
})();
