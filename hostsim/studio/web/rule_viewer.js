// The rule viewer (MATLAB's ruleview): a slider per input; per rule, each antecedent term
// filled up to the input's membership and the conclusion clipped at the rule's firing
// strength; at the bottom the aggregated set with the sampled (solid) and exact (dashed)
// centroid. Everything drawn comes from the engine's explain; the page only draws.
'use strict';
window.Studio = window.Studio || {};

Studio.ruleViewer = (function() {
  const ROW = 18, AGG = 70, TOP = 18, LEFT = 34, RIGHT = 44, CURVE_POINTS = 64;
  let canvas, ctx, slidersEl, outputsEl, cb;
  let signature = '', sliders = [], curves = null, curvesModel = null;

  function init(callbacks) {
    canvas = document.getElementById('ruleview-canvas');
    ctx = canvas.getContext('2d');
    slidersEl = document.getElementById('ruleview-inputs');
    outputsEl = document.getElementById('ruleview-outputs');
    cb = callbacks;
  }

  function buildSliders(model) {
    slidersEl.replaceChildren();
    outputsEl.replaceChildren();
    sliders = model.inputs.map((v, i) => {
      const s = Studio.controls.slider({
        id: `ruleview-in-${i}`,
        label: v.name,
        min: v.min,
        max: v.max,
        step: (v.max - v.min) / 1000,
        typed: true,
        onValue: (x) => cb.onInput(i, x),
      });
      slidersEl.appendChild(s.wrap);
      return s;
    });
    model.outputs.forEach((v, o) => {
      const p = document.createElement('p');
      p.innerHTML = `<span class="out-name"></span>: sampled centroid <output id="ruleview-out-${
          o}-sampled"></output>,
        exact centroid <output id="ruleview-out-${o}-exact"></output>`;
      p.querySelector('.out-name').textContent = v.name;
      outputsEl.appendChild(p);
    });
  }

  // Each term's curve sampled once per model, reused by every redraw of a slider move.
  function termCurves(model) {
    if (curvesModel === model) return curves;
    const sample = (v) => v.terms.map(
        (t) => Studio.draw.linspace(v.min, v.max, CURVE_POINTS)
                   .map((x) => Studio.shapes.membership(t, x)));
    curves = {inputs: model.inputs.map(sample), outputs: model.outputs.map(sample)};
    curvesModel = model;
    return curves;
  }

  function render(model, inputs, explain) {
    if (!model) {
      slidersEl.replaceChildren();
      outputsEl.replaceChildren();
      signature = '';
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      return;
    }
    const sig = Studio.controls.variablesSignature(model);
    if (sig !== signature) {
      signature = sig;
      buildSliders(model);
    }
    inputs.forEach((x, i) => {
      if (document.activeElement !== sliders[i].range) sliders[i].range.value = String(x);
      if (document.activeElement !== sliders[i].num) sliders[i].num.value = String(x);
    });
    explain.sampledCentroid.forEach((c, o) => {
      // null: a weighted-average output, which has no centroid.
      const text = (x) => (x === null ? 'none' : String(x));
      document.getElementById(`ruleview-out-${o}-sampled`).value = text(c);
      document.getElementById(`ruleview-out-${o}-exact`).value = text(explain.exactCentroid[o]);
    });
    draw(model, inputs, explain);
  }

  function draw(model, inputs, explain) {
    const nIn = model.inputs.length, nOut = model.outputs.length, nRules = model.rules.length;
    const height = TOP + nRules * ROW + AGG + 24;
    if (canvas.height !== height) canvas.height = height;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const colW = (canvas.width - LEFT - RIGHT) / (nIn + nOut);
    const c = termCurves(model);
    ctx.font = '11px sans-serif';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#222';
    ctx.textAlign = 'center';
    [...model.inputs, ...model.outputs].forEach(
        (v, k) => ctx.fillText(v.name, LEFT + (k + 0.5) * colW, TOP / 2));
    const strength = new Map(explain.rules.map((r) => [r.index, r.strength]));

    // One cell: a curve over its column, filled below `cap` (membership or firing strength).
    function cell(col, row, ys, cap, fill) {
      const x0 = LEFT + col * colW + 3, w = colW - 6, y0 = TOP + row * ROW + ROW - 2, h = ROW - 4;
      ctx.beginPath();
      ctx.moveTo(x0, y0);
      ys.forEach((y, k) => ctx.lineTo(x0 + (k / (ys.length - 1)) * w, y0 - Math.min(y, cap) * h));
      ctx.lineTo(x0 + w, y0);
      ctx.fillStyle = fill;
      ctx.fill();
      ctx.beginPath();
      ys.forEach(
          (y, k) =>
              (k ? ctx.lineTo : ctx.moveTo).call(ctx, x0 + (k / (ys.length - 1)) * w, y0 - y * h));
      ctx.strokeStyle = '#555';
      ctx.stroke();
    }
    model.rules.forEach((rule, r) => {
      ctx.fillStyle = '#222';
      ctx.textAlign = 'right';
      ctx.fillText(String(rule.number), LEFT - 6, TOP + r * ROW + ROW / 2);
      (rule.inputs || []).forEach((t, i) => {
        if (t >= 0) cell(i, r, c.inputs[i][t], explain.memberships[i][t], '#f5c342');
      });
      const s = strength.get(rule.index) || 0;
      rule.outputs.forEach((t, o) => {
        if (t >= 0 && o < nOut) cell(nIn + o, r, c.outputs[o][t], s, '#5b8fd6');
      });
      ctx.fillStyle = '#222';
      ctx.textAlign = 'left';
      ctx.fillText(s.toFixed(3), canvas.width - RIGHT + 4, TOP + r * ROW + ROW / 2);
    });
    // Input lines across every rule row.
    ctx.strokeStyle = '#d62728';
    model.inputs.forEach((v, i) => {
      const x = LEFT + i * colW + 3 + ((inputs[i] - v.min) / (v.max - v.min)) * (colW - 6);
      ctx.beginPath();
      ctx.moveTo(x, TOP);
      ctx.lineTo(x, TOP + nRules * ROW);
      ctx.stroke();
    });
    // The aggregated set of each output and its two centroids.
    model.outputs.forEach((v, o) => {
      const agg = explain.aggregated[o];
      const x0 = LEFT + (nIn + o) * colW + 3, w = colW - 6, y0 = TOP + nRules * ROW + AGG,
            h = AGG - 12;
      const px = (x) => x0 + ((x - v.min) / (v.max - v.min)) * w;
      ctx.beginPath();
      ctx.moveTo(px(agg.x[0]), y0);
      agg.x.forEach((x, k) => ctx.lineTo(px(x), y0 - agg.y[k] * h));
      ctx.lineTo(px(agg.x[agg.x.length - 1]), y0);
      ctx.fillStyle = '#5b8fd6';
      ctx.fill();
      ctx.strokeStyle = '#333';
      ctx.strokeRect(x0, y0 - h, w, h);
      const line = (x, dash, color) => {
        ctx.save();
        ctx.setLineDash(dash);
        ctx.strokeStyle = color;
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(px(x), y0 - h);
        ctx.lineTo(px(x), y0);
        ctx.stroke();
        ctx.restore();
      };
      if (explain.sampledCentroid[o] !== null) line(explain.sampledCentroid[o], [], '#d62728');
      if (explain.exactCentroid[o] !== null) line(explain.exactCentroid[o], [4, 3], '#111');
      ctx.fillStyle = '#222';
      ctx.textAlign = 'center';
      ctx.fillText(
          `${v.name} = ${Studio.draw.fmt(explain.sampledCentroid[o])} (exact ${
              Studio.draw.fmt(explain.exactCentroid[o])})`,
          x0 + w / 2, y0 + 12);
    });
    ctx.textAlign = 'left';
    ctx.fillStyle = '#222';
    ctx.fillText('aggregated', 2, TOP + nRules * ROW + AGG / 2);
  }

  return {init, render};
})();
