// The membership-function editor: each variable's terms plotted in SVG, each parameter editable
// by dragging its handle (a vertex, a mean, a width), by the arrow keys on a focused handle, or
// by typing. The range and an output's sample count are edited the same way. Every change goes
// to the engine first; a change it refuses is undone and its diagnostic shown.
'use strict';
window.Studio = window.Studio || {};

Studio.mfEditor = (function() {
  const SVG = 'http://www.w3.org/2000/svg';
  const W = 460, H = 150, M = {left: 36, right: 12, top: 10, bottom: 24};
  const palette =
      ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf'];
  let root, cb, signature = '', views = [];

  function init(callbacks) {
    root = document.getElementById('mf-vars');
    cb = callbacks;
  }

  function variables(model) {
    return [
      ...model.inputs.map((v, i) => ({kind: 'input', index: i, v})),
      ...model.outputs.map((v, i) => ({kind: 'output', index: i, v}))
    ];
  }
  function shapeSignature(model) {
    return variables(model)
        .map(
            (e) =>
                e.kind + e.v.name + e.v.terms.map((t) => t.name + t.shape + t.params.length).join())
        .join('|');
  }

  function render(model) {
    if (!model) {
      root.replaceChildren();
      signature = '';
      views = [];
      return;
    }
    const sig = shapeSignature(model);
    if (sig !== signature) {
      signature = sig;
      root.replaceChildren();
      views = variables(model).map(build);
    }
    variables(model).forEach((e, k) => update(views[k], e.v));
  }

  function el(tag, attrs, ns) {
    const e = ns ? document.createElementNS(SVG, tag) : document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    return e;
  }
  // A typed field; its label names the variable and term in full for screen readers and tests,
  // while only the last words show (the legend and the term name are next to it).
  function numberField(id, hiddenPrefix, shown, step, onCommit) {
    const wrap = el('span', {class: 'field'});
    const label = el('label', { for: id
    });
    const prefix = el('span', {class: 'visually-hidden'});
    prefix.textContent = hiddenPrefix + ' ';
    label.append(prefix, shown);
    const input = el('input', {id, type: 'number', step: step || 'any'});
    input.addEventListener('change', () => onCommit(Number(input.value), input));
    wrap.append(label, input);
    return {wrap, input};
  }

  function build(entry) {
    const {kind, index, v} = entry;
    const id = `mf-${kind}-${index}`;
    const fs = el('fieldset', {class: 'mf-var', id});
    const legend = el('legend');
    legend.textContent = `${kind} ${v.name}`;
    fs.appendChild(legend);
    const view = {entry, fs, terms: [], v};

    const range = el('div', {class: 'row'});
    view.min = numberField(`${id}-min`, v.name, 'range min', 'any', () => commitRange(view));
    view.max = numberField(`${id}-max`, v.name, 'range max', 'any', () => commitRange(view));
    range.append(view.min.wrap, view.max.wrap);
    if (kind === 'output') {
      view.samples = numberField(`${id}-samples`, v.name, 'samples', '1', (n, input) => {
        const r = cb.onSamples(index, n);
        if (!r.ok) {
          input.value = String(view.v.samples);
          cb.onRefused(r.diagnostics);
        }
      });
      range.appendChild(view.samples.wrap);
    }
    fs.appendChild(range);

    const svg =
        el('svg', {
          width: W,
          height: H,
          viewBox: `0 0 ${W} ${H}`,
          class: 'mf-plot',
          role: 'group',
          'aria-label': `${v.name} membership functions`
        },
           true);
    view.svg = svg;
    view.axis = el('g', {class: 'mf-axis'}, true);
    svg.appendChild(view.axis);
    view.holes = el('g', {class: 'mf-holes'}, true);
    svg.appendChild(view.holes);
    const table = el('div', {class: 'mf-params'});
    v.terms.forEach((t, ti) => {
      const color = palette[ti % palette.length];
      const path = el('path', {class: 'mf-curve', stroke: color, fill: 'none'}, true);
      svg.appendChild(path);
      const tv = {path, handles: [], inputs: [], color, name: null};
      Studio.shapes.handles(t).forEach((h, hi) => {
        const c =
            el('circle', {
              r: 6,
              class: 'mf-handle',
              fill: color,
              tabindex: 0,
              role: 'slider',
              'aria-label':
                  `${v.name} ${t.name} ${Studio.shapes.paramName(t.shape, h.param)} handle`,
              'data-term': t.name,
              'data-handle': String(hi)
            },
               true);
        attachDrag(view, ti, hi, c);
        tv.handles.push(c);
        svg.appendChild(c);
      });
      const row = el('div', {class: 'mf-term'});
      const name = el('span', {class: 'mf-term-name'});
      name.style.color = color;
      name.textContent = `${t.name} (${t.shape})`;
      tv.name = name;
      row.appendChild(name);
      t.params.forEach((_, pi) => {
        const f = numberField(
            `${id}-t${ti}-p${pi}`, `${v.name} ${t.name}`, Studio.shapes.paramName(t.shape, pi),
            'any', (x) => {
              const p = view.v.terms[ti].params.slice();
              p[pi] = x;
              commitParams(view, ti, p, true);
            });
        tv.inputs.push(f.input);
        row.appendChild(f.wrap);
      });
      table.appendChild(row);
      view.terms.push(tv);
    });
    fs.append(svg, table);
    root.appendChild(fs);
    return view;
  }

  const toX = (view, x) =>
      M.left + ((x - view.v.min) / (view.v.max - view.v.min)) * (W - M.left - M.right);
  const toY = (y) => H - M.bottom - y * (H - M.top - M.bottom);
  const fromX = (view, px) =>
      view.v.min + ((px - M.left) / (W - M.left - M.right)) * (view.v.max - view.v.min);

  function update(view, v) {
    view.v = v;
    const keep = (input, value) => {
      if (document.activeElement !== input) input.value = String(value);
    };
    keep(view.min.input, v.min);
    keep(view.max.input, v.max);
    if (view.samples) keep(view.samples.input, v.samples);
    view.axis.replaceChildren();
    const axisY = toY(0);
    view.axis.appendChild(
        el('line', {x1: M.left, x2: W - M.right, y1: axisY, y2: axisY, stroke: '#444'}, true));
    view.axis.appendChild(
        el('line', {x1: M.left, x2: M.left, y1: toY(1), y2: axisY, stroke: '#444'}, true));
    for (const x of Studio.draw.linspace(v.min, v.max, 5)) {
      const t =
          el('text', {x: toX(view, x), y: H - 8, 'text-anchor': 'middle', class: 'mf-tick'}, true);
      t.textContent = Studio.draw.fmt(x);
      view.axis.appendChild(t);
    }
    const xs = Studio.draw.linspace(v.min, v.max, 161);
    v.terms.forEach((t, ti) => {
      const tv = view.terms[ti];
      if (Studio.shapes.kind(t.shape) === 'singleton') {
        const px = toX(view, t.params[0]);
        tv.path.setAttribute('d', `M${px},${toY(0)}V${toY(1)}`);
      } else {
        tv.path.setAttribute(
            'd',
            'M' +
                xs.map(
                      (x) => `${toX(view, x).toFixed(2)},${
                          toY(Studio.shapes.membership(t, x)).toFixed(2)}`)
                    .join('L'));
      }
      Studio.shapes.handles(t).forEach((h, hi) => {
        const c = tv.handles[hi];
        c.setAttribute('cx', toX(view, h.x).toFixed(2));
        c.setAttribute('cy', toY(h.y).toFixed(2));
        c.setAttribute('aria-valuenow', String(h.x));
        c.setAttribute('visibility', h.x < v.min || h.x > v.max ? 'hidden' : 'visible');
      });
      t.params.forEach((p, pi) => keep(tv.inputs[pi], p));
    });
  }

  function commitParams(view, ti, params, final) {
    const {kind, index} = view.entry;
    const r = cb.onTermParams(kind, index, ti, params, final);
    if (!r.ok) cb.onRefused(r.diagnostics);
    return r.ok;
  }
  function commitRange(view) {
    const {kind, index} = view.entry;
    const r = cb.onRange(kind, index, Number(view.min.input.value), Number(view.max.input.value));
    if (!r.ok) {
      view.min.input.value = String(view.v.min);
      view.max.input.value = String(view.v.max);
      cb.onRefused(r.diagnostics);
    }
  }

  function moveHandle(view, ti, hi, x, final) {
    const term = view.v.terms[ti];
    const h = Studio.shapes.handles(term)[hi];
    commitParams(view, ti, h.set(term.params, x), final);
  }

  function attachDrag(view, ti, hi, circle) {
    circle.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      circle.setPointerCapture(e.pointerId);
      circle.focus();
      const box = view.svg.getBoundingClientRect();
      const scale = W / box.width;
      // Grabbed off its centre, the handle keeps that offset instead of jumping to the pointer.
      const grab =
          (e.clientX - box.left) * scale - toX(view, Studio.shapes.handles(view.v.terms[ti])[hi].x);
      const at = (ev) => fromX(view, (ev.clientX - box.left) * scale - grab);
      const move = (ev) => moveHandle(view, ti, hi, at(ev), false);
      const up = (ev) => {
        circle.removeEventListener('pointermove', move);
        circle.removeEventListener('pointerup', up);
        circle.removeEventListener('pointercancel', up);
        moveHandle(view, ti, hi, at(ev), true);
      };
      circle.addEventListener('pointermove', move);
      circle.addEventListener('pointerup', up);
      circle.addEventListener('pointercancel', up);
    });
    circle.addEventListener('keydown', (e) => {
      const step = (view.v.max - view.v.min) * (e.shiftKey ? 0.001 : 0.01);
      const dx = {ArrowLeft: -step, ArrowDown: -step, ArrowRight: step, ArrowUp: step}[e.key];
      if (dx === undefined) return;
      e.preventDefault();
      const h = Studio.shapes.handles(view.v.terms[ti])[hi];
      moveHandle(view, ti, hi, h.x + dx, true);
    });
  }

  // Lint findings about terms ("term 'T' of input 'V' ...": unused, too narrow) mark the term's
  // name; a coverage hole ("input 'V': ... on [a, b]") is shaded on the variable's plot.
  function showLint(findings) {
    for (const view of views) {
      for (const tv of view.terms) {
        tv.name.classList.remove('lint-term');
        tv.name.removeAttribute('title');
      }
      view.holes.replaceChildren();
    }
    const find = (kind, name) =>
        views.find((view) => view.entry.kind === kind && view.v.name === name);
    for (const f of findings) {
      const term = /term '([^']+)' of (input|output) '([^']+)'/.exec(f.message);
      if (term) {
        const view = find(term[2], term[3]);
        const ti = view ? view.v.terms.findIndex((t) => t.name === term[1]) : -1;
        if (ti >= 0) {
          const name = view.terms[ti].name;
          name.classList.add('lint-term');
          name.title = (name.title ? name.title + '\n' : '') + `${f.kind}: ${f.message}`;
        }
      }
      const hole = /(input|output) '([^']+)': .* on \[([^,\]]+), ([^\]]+)\]/.exec(f.message);
      const view = hole && find(hole[1], hole[2]);
      if (view) {
        const x0 = toX(view, Number(hole[3])), x1 = toX(view, Number(hole[4]));
        const band =
            el('rect', {
              x: x0,
              y: toY(1),
              width: Math.max(2, x1 - x0),
              height: toY(0) - toY(1),
              class: 'mf-hole'
            },
               true);
        const title = el('title', {}, true);
        title.textContent = f.message;
        band.appendChild(title);
        view.holes.appendChild(band);
      }
    }
  }

  return {init, render, showLint};
})();
