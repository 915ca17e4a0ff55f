// The Rules panel: a grid rule base as one table per term of a chosen input, each cell a choice
// of the output term; any other rule base as its rules' text. Lint findings are drawn on the
// cells (or rules) they name, and listed below; load diagnostics are shown at line:column.
'use strict';
window.Studio = window.Studio || {};

Studio.rulesPanel = (function() {
  let gridEl, listEl, lintEl, splitEl, outputEl, diagEl, sourceEl;
  let onChoose = null;         // (ruleIndex, termIndex, outputIndex) => void
  let cellByRule = new Map();  // rule index -> <td> (or <li> in the list view)
  let cellByKey = new Map();   // "t0,t1,t2" -> <td>

  function init(callbacks) {
    gridEl = document.getElementById('rule-grid');
    listEl = document.getElementById('rule-list');
    lintEl = document.getElementById('lint-list');
    splitEl = document.getElementById('grid-split');
    outputEl = document.getElementById('grid-output');
    diagEl = document.getElementById('diagnostics');
    sourceEl = document.getElementById('source-text');
    onChoose = callbacks.onChoose;
    splitEl.addEventListener('change', () => callbacks.onSplit());
    outputEl.addEventListener('change', () => callbacks.onSplit());
  }

  // "MHM": the initials of a rule's input terms, the way the study and the shipped file name rules.
  function code(model, termIndices) {
    return termIndices.map((t, i) => (t < 0 ? '*' : model.inputs[i].terms[t].name[0].toUpperCase()))
        .join('');
  }
  function antecedent(model, termIndices) {
    return termIndices
        .map(
            (t, i) => `${model.inputs[i].name} IS ${t < 0 ? 'any' : model.inputs[i].terms[t].name}`)
        .join(' AND ');
  }

  function isEditableGrid(model) {
    return model.grid && model.grid.isGrid && model.outputs.length >= 1 &&
        (model.inputs.length === 2 || model.inputs.length === 3);
  }

  function render(model) {
    // The grid is rebuilt after each edit: the cell chosen with the keyboard keeps the focus.
    const focused = gridEl.contains(document.activeElement) ? document.activeElement.id : '';
    cellByRule = new Map();
    cellByKey = new Map();
    gridEl.replaceChildren();
    listEl.replaceChildren();
    if (!model) {
      document.getElementById('grid-split-wrap').hidden = true;
      document.getElementById('grid-output-wrap').hidden = true;
      return;
    }
    if (isEditableGrid(model))
      renderGrid(model);
    else
      renderList(model);
    const again = focused && document.getElementById(focused);
    if (again) again.focus();
  }

  function renderGrid(model) {
    const n = model.inputs.length;
    const previous = splitEl.value;
    splitEl.replaceChildren(...model.inputs.map((v, i) => new Option(v.name, String(i))));
    splitEl.value = previous !== '' && Number(previous) < n ? previous : '0';
    // Two inputs make one table: nothing to choose.
    document.getElementById('grid-split-wrap').hidden = n !== 3;
    const split = n === 3 ? Number(splitEl.value) : -1;
    const others = [...Array(n).keys()].filter((i) => i !== split);
    const [rowIn, colIn] = others;
    // Several outputs: the cells edit one of them at a time.
    const previousOutput = outputEl.value;
    outputEl.replaceChildren(...model.outputs.map((v, i) => new Option(v.name, String(i))));
    outputEl.value = previousOutput !== '' && Number(previousOutput) < model.outputs.length ?
        previousOutput :
        '0';
    document.getElementById('grid-output-wrap').hidden = model.outputs.length === 1;
    const o = Number(outputEl.value);
    const out = model.outputs[o];
    const byKey = new Map(model.rules.map((r) => [r.inputs.join(','), r]));
    const tables = split < 0 ? [-1] : model.inputs[split].terms.map((_, t) => t);
    for (const st of tables) {
      const table = document.createElement('table');
      table.className = 'rule-table';
      const caption = table.createCaption();
      caption.textContent = split < 0 ?
          `${out.name}` :
          `${model.inputs[split].name} IS ${model.inputs[split].terms[st].name}`;
      const head = table.createTHead().insertRow();
      const corner = document.createElement('th');
      corner.textContent =
          `${model.inputs[rowIn].name} \u2193 / ${model.inputs[colIn].name} \u2192`;
      head.appendChild(corner);
      for (const ct of model.inputs[colIn].terms) {
        const th = document.createElement('th');
        th.scope = 'col';
        th.textContent = ct.name;
        head.appendChild(th);
      }
      const body = table.createTBody();
      model.inputs[rowIn].terms.forEach((rt, ri) => {
        const tr = body.insertRow();
        const th = document.createElement('th');
        th.scope = 'row';
        th.textContent = rt.name;
        tr.appendChild(th);
        model.inputs[colIn].terms.forEach((_, ci) => {
          const terms = new Array(n);
          if (split >= 0) terms[split] = st;
          terms[rowIn] = ri;
          terms[colIn] = ci;
          const key = terms.join(',');
          const td = tr.insertCell();
          cellByKey.set(key, td);
          const rule = byKey.get(key);
          const id = `rule-cell-${terms.join('-')}`;
          const label = document.createElement('label');
          label.htmlFor = id;
          label.className = 'visually-hidden';
          const select = document.createElement('select');
          select.id = id;
          if (rule) {
            cellByRule.set(rule.index, td);
            label.textContent = `Rule ${code(model, terms)} (rule ${rule.number}): IF ${
                antecedent(model, terms)} THEN ${out.name} IS`;
            out.terms.forEach((t, k) => select.add(new Option(t.name, String(k))));
            select.value = String(rule.outputs[o]);
            select.addEventListener('change', () => onChoose(rule.index, Number(select.value), o));
          } else {
            label.textContent =
                `Rule ${code(model, terms)}: no rule for IF ${antecedent(model, terms)}`;
            select.add(new Option('\u2014 no rule', ''));
            select.disabled = true;
          }
          td.append(label, select);
          const badge = document.createElement('span');
          badge.className = 'lint-badge';
          td.appendChild(badge);
        });
      });
      gridEl.appendChild(table);
    }
  }

  function renderList(model) {
    document.getElementById('grid-split-wrap').hidden = true;
    document.getElementById('grid-output-wrap').hidden = true;
    splitEl.replaceChildren();
    for (const rule of model.rules) {
      const li = document.createElement('li');
      li.textContent = `RULE ${rule.number} (line ${rule.line}): ${rule.text}`;
      li.dataset.rule = String(rule.index);
      const badge = document.createElement('span');
      badge.className = 'lint-badge';
      li.appendChild(badge);
      cellByRule.set(rule.index, li);
      listEl.appendChild(li);
    }
  }

  // The grid cell a "missing combination" finding is about, from the "INPUT IS TERM" pairs its
  // message names (the finding carries no rule, there being none).
  function missingCell(model, message) {
    const terms = model.inputs.map((v) => {
      const m = new RegExp(`\\b${v.name} IS (\\w+)`, 'i').exec(message);
      return m ? v.terms.findIndex((t) => t.name.toLowerCase() === m[1].toLowerCase()) : -1;
    });
    return terms.every((t) => t >= 0) ? cellByKey.get(terms.join(',')) : undefined;
  }

  function showLint(model, findings, trendsError) {
    for (const el of [...cellByRule.values(), ...cellByKey.values()]) {
      el.classList.remove(
          'lint-contradiction', 'lint-missing', 'lint-trend', 'lint-unused', 'lint-coverage',
          'lint-other');
      el.removeAttribute('title');
      const badge = el.querySelector('.lint-badge');
      if (badge) badge.textContent = '';
    }
    lintEl.replaceChildren();
    if (!model) return;
    if (trendsError) {
      const li = document.createElement('li');
      li.className = 'lint-refused';
      li.dataset.kind = 'trends-refused';
      li.textContent = `trends not checked: ${trendsError}`;
      lintEl.appendChild(li);
    }
    if (findings.length === 0) {
      const li = document.createElement('li');
      li.className = 'lint-none';
      const count = (n, word) => `${n} ${word}${n === 1 ? '' : 's'}`;  // as stiffis check says it
      li.textContent = `0 warnings (${count(model.rules.length, 'rule')}, ${
          count(model.inputs.length, 'input')}, ${count(model.outputs.length, 'output')})`;
      lintEl.appendChild(li);
    }
    const known = ['contradiction', 'missing', 'trend', 'unused', 'coverage'];
    for (const f of findings) {
      const kind = known.includes(f.kind) ? f.kind : 'other';
      const targets = (f.rules || []).map((r) => cellByRule.get(r)).filter(Boolean);
      if (kind === 'missing') {
        const c = missingCell(model, f.message);
        if (c) targets.push(c);
      }
      for (const el of targets) {
        el.classList.add(`lint-${kind}`);
        el.title = (el.title ? el.title + '\n' : '') + `${f.kind}: ${f.message}`;
        const badge = el.querySelector('.lint-badge');
        if (badge && !badge.textContent.includes(kind[0])) badge.textContent += kind[0];
      }
      const li = document.createElement('li');
      li.className = `lint-${kind}`;
      li.dataset.kind = f.kind;
      const where = f.line ? `${f.line}:${f.column}: ` : '';
      li.textContent = `${where}warning: ${f.message} [${f.kind}]`;
      if (targets.length) {
        const go = document.createElement('button');
        go.type = 'button';
        go.textContent = 'show';
        go.setAttribute('aria-label', `Show the rules of: ${f.message}`);
        go.addEventListener('click', () => {
          const s = targets[0].querySelector('select');
          (s || targets[0]).focus();
        });
        li.appendChild(go);
      }
      lintEl.appendChild(li);
    }
  }

  // Load diagnostics, compiler style, each with its source line and a caret under the column.
  function showDiagnostics(fileName, text, diagnostics) {
    diagEl.replaceChildren();
    const lines = text.split('\n');
    for (const d of diagnostics) {
      const block = document.createElement('pre');
      block.className = `diagnostic diagnostic-${d.severity}`;
      block.dataset.line = String(d.line);
      block.dataset.column = String(d.column);
      const src = lines[d.line - 1];
      const gutter = String(d.line).padStart(5);
      let body = `${fileName}:${d.line}:${d.column}: ${d.severity}: ${d.message}`;
      if (src !== undefined) {
        body += `\n${gutter} | ${src}\n${
                ' '.repeat(gutter.length)} | ${' '.repeat(Math.max(0, d.column - 1))}^`;
      }
      block.textContent = body;
      block.tabIndex = 0;
      block.addEventListener('click', () => selectInSource(text, d.line, d.column));
      block.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') selectInSource(text, d.line, d.column);
      });
      diagEl.appendChild(block);
    }
    if (diagnostics.some((d) => d.severity === 'error'))
      document.getElementById('source-details').open = true;
  }

  function selectInSource(text, line, column) {
    const lines = text.split('\n');
    let offset = 0;
    for (let i = 0; i < line - 1 && i < lines.length; i++) offset += lines[i].length + 1;
    offset += Math.max(0, column - 1);
    document.getElementById('source-details').open = true;
    sourceEl.focus();
    sourceEl.setSelectionRange(offset, offset + 1);
  }

  return {init, render, showLint, showDiagnostics, code};
})();
