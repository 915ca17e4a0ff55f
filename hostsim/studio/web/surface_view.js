// The surface panel: an output over two chosen inputs (the others held by their sliders) as a
// heat map with contour lines, the current inputs and the study's postures marked on it.
'use strict';
window.Studio = window.Studio || {};

Studio.surfaceView = (function() {
  const N = 41, BOX = {left: 64, top: 12, width: 400, height: 400}, LEVELS = 9;
  let canvas, ctx, outSel, xSel, ySel, fixedEl, cb, signature = '', fixedSliders = new Map();
  const image = document.createElement('canvas');
  image.width = N;
  image.height = N;
  const imageCtx = image.getContext('2d');
  const pixels = imageCtx.createImageData(N, N);

  function init(callbacks) {
    canvas = document.getElementById('surface-canvas');
    ctx = canvas.getContext('2d');
    outSel = document.getElementById('surface-output');
    xSel = document.getElementById('surface-x');
    ySel = document.getElementById('surface-y');
    fixedEl = document.getElementById('surface-fixed');
    cb = callbacks;
    for (const s of [outSel, xSel, ySel])
      s.addEventListener('change', () => {
        if (xSel.value === ySel.value) {  // keep two distinct axes: swap the other one away
          const free = [...xSel.options].map((o) => o.value).find((v) => v !== xSel.value);
          (s === xSel ? ySel : xSel).value = free;
        }
        signature = '';
        cb.onAxes();
      });
  }

  function buildControls(model) {
    const fill = (sel, vars, value) => {
      sel.replaceChildren(...vars.map((v, i) => new Option(v.name, String(i))));
      sel.value = String(value);
    };
    const keep = (sel, n, dflt) =>
        (sel.value !== '' && Number(sel.value) < n ? Number(sel.value) : dflt);
    const o = keep(outSel, model.outputs.length, 0);
    const x = keep(xSel, model.inputs.length, 0);
    let y = keep(ySel, model.inputs.length, Math.min(1, model.inputs.length - 1));
    if (y === x) y = x === 0 ? Math.min(1, model.inputs.length - 1) : 0;
    fill(outSel, model.outputs, o);
    fill(xSel, model.inputs, x);
    fill(ySel, model.inputs, y);
    fixedEl.replaceChildren();
    fixedSliders = new Map();
    model.inputs.forEach((v, i) => {
      if (i === x || i === y) return;
      const s = Studio.controls.slider({
        id: `surface-fixed-${i}`,
        label: `${v.name} (held)`,
        min: v.min,
        max: v.max,
        step: (v.max - v.min) / 1000,
        onValue: (x) => cb.onInput(i, x),
      });
      fixedEl.appendChild(s.wrap);
      fixedSliders.set(i, s);
    });
  }

  function render(model, inputs, markers) {
    if (!model || model.inputs.length < 2) {
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      return;
    }
    const sig = Studio.controls.variablesSignature(model);
    if (sig !== signature) {
      signature = sig;
      buildControls(model);
    }
    const o = Number(outSel.value), xi = Number(xSel.value), yi = Number(ySel.value);
    for (const [i, s] of fixedSliders) {
      if (document.activeElement !== s.range) s.range.value = String(inputs[i]);
      s.out.value = Studio.draw.fmt(inputs[i]);
    }
    const surf = cb.surface(o, xi, yi, inputs, N, N);
    const out = model.outputs[o], vx = model.inputs[xi], vy = model.inputs[yi];
    const lo = out.min, hi = out.max;
    for (let iy = 0; iy < N; iy++) {
      for (let ix = 0; ix < N; ix++) {
        const [r, g, b] = Studio.draw.color((surf.z[iy * N + ix] - lo) / (hi - lo));
        const p = ((N - 1 - iy) * N + ix) * 4;
        pixels.data[p] = r;
        pixels.data[p + 1] = g;
        pixels.data[p + 2] = b;
        pixels.data[p + 3] = 255;
      }
    }
    imageCtx.putImageData(pixels, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.imageSmoothingEnabled = true;
    // Cell centres sit on the grid points: the image's half-pixel border lies outside the box.
    const cw = BOX.width / (N - 1), chh = BOX.height / (N - 1);
    ctx.save();
    ctx.beginPath();
    ctx.rect(BOX.left, BOX.top, BOX.width, BOX.height);
    ctx.clip();
    ctx.drawImage(image, BOX.left - cw / 2, BOX.top - chh / 2, BOX.width + cw, BOX.height + chh);
    ctx.restore();
    const gx = (fx) => BOX.left + fx * cw, gy = (fy) => BOX.top + BOX.height - fy * chh;
    ctx.strokeStyle = 'rgba(255,255,255,0.85)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let k = 1; k <= LEVELS; k++) {
      const level = lo + ((hi - lo) * k) / (LEVELS + 1);
      for (const s of Studio.contours(surf.z, N, N, level)) {
        ctx.moveTo(gx(s[0]), gy(s[1]));
        ctx.lineTo(gx(s[2]), gy(s[3]));
      }
    }
    ctx.stroke();
    Studio.draw.axes(ctx, BOX, vx.min, vx.max, vy.min, vy.max, vx.name, vy.name);
    const px = (x) => BOX.left + ((x - vx.min) / (vx.max - vx.min)) * BOX.width;
    const py = (y) => BOX.top + BOX.height - ((y - vy.min) / (vy.max - vy.min)) * BOX.height;
    // The study's postures (from the posture panel), where they fall on these axes.
    ctx.font = 'bold 11px sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    for (const m of markers || []) {
      const x = px(m.inputs[xi]), y = py(m.inputs[yi]);
      ctx.fillStyle = m.current ? '#ff3b30' : '#fff';
      ctx.strokeStyle = '#000';
      ctx.beginPath();
      ctx.arc(x, y, 4, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      ctx.fillText(m.label, x + 5, y - 2);
    }
    const cx = px(inputs[xi]), cy = py(inputs[yi]);
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(cx - 7, cy);
    ctx.lineTo(cx + 7, cy);
    ctx.moveTo(cx, cy - 7);
    ctx.lineTo(cx, cy + 7);
    ctx.stroke();
    ctx.lineWidth = 1;
    // Colour bar with the contour levels.
    const bar = {left: BOX.left + BOX.width + 20, top: BOX.top, width: 14, height: BOX.height};
    ctx.fillStyle = Studio.draw.colorGradient(ctx, bar.top + bar.height, bar.top);
    ctx.fillRect(bar.left, bar.top, bar.width, bar.height);
    ctx.strokeStyle = '#444';
    ctx.strokeRect(bar.left, bar.top, bar.width, bar.height);
    ctx.fillStyle = '#222';
    ctx.font = '11px sans-serif';
    ctx.textBaseline = 'middle';
    for (const v of Studio.draw.linspace(lo, hi, 5))
      ctx.fillText(
          Studio.draw.fmt(v), bar.left + bar.width + 4,
          bar.top + bar.height - ((v - lo) / (hi - lo)) * bar.height);
    ctx.save();
    ctx.translate(bar.left + bar.width + 50, bar.top + bar.height / 2);
    ctx.rotate(Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.fillText(out.name, 0, 0);
    ctx.restore();
  }

  return {init, render};
})();
