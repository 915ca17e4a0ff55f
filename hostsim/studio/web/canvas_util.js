// Small drawing helpers shared by the rule viewer, the surface and the membership plots.
'use strict';
window.Studio = window.Studio || {};

Studio.draw = (function() {
  function linspace(a, b, n) {
    const out = new Array(n);
    for (let i = 0; i < n; i++) out[i] = n === 1 ? a : a + ((b - a) * i) / (n - 1);
    return out;
  }

  // Short, stable number text: enough digits to tell neighbouring ticks apart.
  function fmt(v) {
    if (!isFinite(v)) return String(v);
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(3);
    return String(Number(v.toPrecision(5)));
  }

  // A perceptually ordered blue -> yellow ramp (viridis, 5 stops), t in [0, 1].
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  function color(t) {
    t = Math.min(1, Math.max(0, t)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(t));
    const f = t - i;
    return stops[i].map((c, k) => Math.round(c + f * (stops[i + 1][k] - c)));
  }

  // x/y axes with ticks inside the box (left, top, width, height) of a 2D context.
  function axes(ctx, box, xmin, xmax, ymin, ymax, xlabel, ylabel) {
    ctx.save();
    ctx.strokeStyle = '#444';
    ctx.fillStyle = '#222';
    ctx.font = '11px sans-serif';
    ctx.strokeRect(box.left, box.top, box.width, box.height);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const v of linspace(xmin, xmax, 5)) {
      const x = box.left + ((v - xmin) / (xmax - xmin)) * box.width;
      ctx.beginPath();
      ctx.moveTo(x, box.top + box.height);
      ctx.lineTo(x, box.top + box.height + 4);
      ctx.stroke();
      ctx.fillText(fmt(v), x, box.top + box.height + 6);
    }
    if (xlabel) ctx.fillText(xlabel, box.left + box.width / 2, box.top + box.height + 20);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    if (ymax > ymin) {
      for (const v of linspace(ymin, ymax, 5)) {
        const y = box.top + box.height - ((v - ymin) / (ymax - ymin)) * box.height;
        ctx.beginPath();
        ctx.moveTo(box.left - 4, y);
        ctx.lineTo(box.left, y);
        ctx.stroke();
        ctx.fillText(fmt(v), box.left - 6, y);
      }
    }
    if (ylabel) {
      ctx.translate(box.left - 52, box.top + box.height / 2);
      ctx.rotate(-Math.PI / 2);
      ctx.textAlign = 'center';
      ctx.fillText(ylabel, 0, 0);
    }
    ctx.restore();
  }

  // The same ramp as a vertical canvas gradient from y0 (t = 0) to y1 (t = 1): one fill, the
  // colours of color() (both interpolate linearly between the stops).
  function colorGradient(ctx, y0, y1) {
    const g = ctx.createLinearGradient(0, y0, 0, y1);
    stops.forEach((c, i) => g.addColorStop(i / (stops.length - 1), `rgb(${c[0]},${c[1]},${c[2]})`));
    return g;
  }

  return {linspace, fmt, color, colorGradient, axes};
})();
