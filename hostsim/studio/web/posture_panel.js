// The posture panel: six joint angles (sliders, or a pasted row), a robot preset and the load;
// shows the kernel's stiffness, deformation and indices and the rule file's output for the
// inputs the kernel gives. The study's postures are offered in a list.
'use strict';
window.Studio = window.Studio || {};

Studio.posturePanel = (function() {
  let cb, joints = [], robotSel, studySel, pasteEl, resultEl, force = [];
  const robotFiles = new Map();  // option value -> the robot file's text, which kernel() takes
  let postures = [];

  function init(callbacks) {
    cb = callbacks;
    robotSel = document.getElementById('posture-robot');
    studySel = document.getElementById('posture-study');
    pasteEl = document.getElementById('posture-paste');
    resultEl = document.getElementById('posture-result');
    force = ['posture-fx', 'posture-fy', 'posture-fz'].map((id) => document.getElementById(id));
    const box = document.getElementById('posture-joints');
    for (let j = 0; j < 6; j++) {
      const s = Studio.controls.slider({
        id: `posture-q${j + 1}`,
        label: `q${j + 1} (deg)`,
        min: -180,
        max: 180,
        step: 0.01,
        value: 0,
        typed: true,
        onValue: () => {
          studySel.value = '';
          cb.onChange();
        },
      });
      box.appendChild(s.wrap);
      joints.push(s);
    }
    robotSel.addEventListener('change', () => cb.onRobot());
    const robotFile = document.getElementById('posture-robot-file');
    robotFile.addEventListener('change', async () => {
      const f = robotFile.files[0];
      if (!f) return;
      const value = `file:${robotFiles.size}`;
      robotFiles.set(value, await f.text());
      robotSel.add(new Option(`file ${f.name}`, value));
      robotSel.value = value;
      cb.onRobot();
    });
    for (const f of force) f.addEventListener('change', () => cb.onChange());
    studySel.addEventListener('change', () => {
      const p = postures[Number(studySel.value)];
      if (p) {
        setAngles(p.qDeg);
        cb.onChange();
      }
    });
    document.getElementById('posture-apply').addEventListener('click', applyPasted);
    pasteEl.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') applyPasted();
    });
    document.getElementById('posture-to-inputs')
        .addEventListener('click', () => cb.onUseAsInputs());
  }

  function applyPasted() {
    const values = pasteEl.value.split(/[\s,;]+/).filter((s) => s !== '').map(Number);
    if (values.length !== 6 || values.some((v) => !isFinite(v))) {
      cb.onStatus(`posture: expected 6 angles in degrees, got "${pasteEl.value}"`);
      return;
    }
    setAngles(values);
    studySel.value = '';
    cb.onChange();
  }

  function setAngles(q) {
    q.forEach((v, j) => {
      joints[j].range.value = String(v);
      joints[j].num.value = String(v);
    });
  }
  function setPostures(list) {
    postures = list;
    studySel.replaceChildren(
        new Option('(custom)', ''), ...list.map((p, i) => new Option(p.name, String(i))));
    if (list.length) {
      studySel.value = '0';
      setAngles(list[0].qDeg);
    }
  }

  const angles = () => joints.map((j) => Number(j.num.value));
  const load = () => force.map((f) => Number(f.value));
  const robot = () => robotFiles.get(robotSel.value) || robotSel.value;

  // The kernel's answer; fisInputs are what the shipped config binds the rule inputs to, and
  // fisOutputs the current rules' answer for them (the firmware's cycle, in one call).
  function show(result, model) {
    if (!result) {  // the kernel refused (the status says why): no stale numbers
      resultEl.replaceChildren();
      return;
    }
    const rows = [
      ['kernel status', result.status, ''],
      ['near singular', result.nearSingular ? 'yes' : 'no', ''],
      ['deflection under the load', result.deflectionMm, 'mm'],
      ['stiffness along the load', result.workingStiffnessNPerMm, 'N/mm'],
      ['normal stiffness', result.normalStiffnessNPerMm, 'N/mm'],
      ['minimum stiffness', result.minStiffnessNPerMm, 'N/mm'],
      ['maximum stiffness', result.maxStiffnessNPerMm, 'N/mm'],
      ['condition number', result.conditionNumber, ''],
      ['manipulability', result.manipulability, ''],
      ['flags', result.flags, ''],
    ];
    if (model) {
      (result.fisInputs || []).forEach((v, i) => {
        if (i < model.inputs.length) {
          rows.push([`rule input ${model.inputs[i].name}`, v === null ? 'not bound' : v, '']);
        }
      });
      (result.fisOutputs || []).forEach((v, o) => {
        if (o < model.outputs.length) rows.push([`rule output ${model.outputs[o].name}`, v, '']);
      });
    }
    resultEl.replaceChildren();
    for (const [name, value, unit] of rows) {
      const tr = resultEl.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = name;
      tr.appendChild(th);
      const cell = tr.insertCell();
      cell.textContent =
          typeof value === 'number' ? `${Studio.draw.fmt(value)} ${unit}`.trim() : String(value);
      if (typeof value === 'number') cell.dataset.value = String(value);  // every digit, for tests
    }
  }

  return {init, setPostures, angles, load, robot, show, postures: () => postures};
})();
