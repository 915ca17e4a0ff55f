// Labelled controls the panels share: a slider with its typed twin, and the signature of a
// model's variables (a panel rebuilds its sliders only when that changes).
'use strict';
window.Studio = window.Studio || {};

Studio.controls = (function() {
  // A range input labelled `label`, and a number input (labelled `label value`, shown to
  // screen readers only) or an <output> beside it. onValue(number) on every move or typed value.
  function slider({id, label, min, max, step, value, typed, onValue}) {
    const wrap = document.createElement('div');
    wrap.className = 'slider';
    const name = document.createElement('label');
    name.htmlFor = id;
    name.textContent = label;
    const range = document.createElement('input');
    Object.assign(range, {type: 'range', id, min, max, step});
    if (value !== undefined) range.value = String(value);
    wrap.append(name, range);
    let num = null, out = null;
    if (typed) {
      const numLabel = document.createElement('label');
      numLabel.htmlFor = `${id}-value`;
      numLabel.className = 'visually-hidden';
      numLabel.textContent = `${label} value`;
      num = document.createElement('input');
      Object.assign(num, {type: 'number', id: `${id}-value`, step: 'any'});
      if (value !== undefined) num.value = String(value);
      num.addEventListener('change', () => {
        range.value = num.value;
        onValue(Number(num.value));
      });
      wrap.append(numLabel, num);
    } else {
      out = document.createElement('output');
      out.htmlFor = id;
      wrap.appendChild(out);
    }
    range.addEventListener('input', () => {
      if (num) num.value = range.value;
      onValue(Number(range.value));
    });
    return {wrap, range, num, out};
  }

  // Names and ranges of the inputs, names of the outputs.
  function variablesSignature(model) {
    return model.inputs.map((v) => `${v.name}${v.min}${v.max}`).join() + '/' +
        model.outputs.map((v) => v.name).join();
  }

  return {slider, variablesSignature};
})();
