// StiffisCore: the studio page's JavaScript API over stiffis_core.wasm, the very C++ core the
// firmware runs (fuzzy engine, rule formats, kernel) and the lint of `stiffis check`, compiled
// by emscripten. A plain script (no npm, no bundler): it defines the global `StiffisCore`, and
// under node it is also module.exports.
//
//   const core = await StiffisCore.create();  // loads stiffis_core.js/.wasm from this folder
//   const r = core.load(text);                // {ok, diagnostics, model}
//   core.evaluate([1200, 0.04, 0.05]).outputs // [15.233368140133766]
//
// Numbers cross the boundary as doubles, never rounded: arrays through the module's memory,
// single values in JSON written with %.17g (JSON.parse gives back the same double). Calls are
// synchronous after create(). A call the core refuses (bad index, no system loaded, an input
// that is not a number) throws a StiffisCoreError whose `diagnostics` say why; load() and the
// set*() edits answer {ok:false, diagnostics} instead, and a refused edit changes nothing.
// Opened from file://, where browsers refuse to fetch the .wasm, the binary comes from
// stiffis_core_wasm.js (the same bytes as base64, beside it).
(function (root) {
  'use strict';

  const FORMATS = {auto: 0, fcl: 1, fis: 2};
  const VARIABLE_KINDS = {input: 0, output: 1};
  const isNode = typeof process === 'object' && process.versions != null &&
                 process.versions.node != null && typeof window === 'undefined';
  // The folder this script was loaded from: the .js and .wasm are looked up beside it.
  const here = isNode ? __dirname + '/'
                      : (document.currentScript && document.currentScript.src
                             ? document.currentScript.src.replace(/[^/]*([?#].*)?$/, '')
                             : '');

  class StiffisCoreError extends Error {
    constructor(diagnostics) {
      super(diagnostics.map((d) => (d.line ? d.line + ':' + d.column + ': ' : '') + d.message)
                .join('\n'));
      this.name = 'StiffisCoreError';
      this.diagnostics = diagnostics;  // [{line, column, severity, message}]
    }
  }

  function loadScript(url) {
    return new Promise((resolve, reject) => {
      const script = document.createElement('script');
      script.src = url;
      script.onload = resolve;
      script.onerror = () => reject(new Error('cannot load ' + url));
      document.head.appendChild(script);
    });
  }

  function fromBase64(text) {
    const bytes = atob(text);
    const out = new Uint8Array(bytes.length);
    for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
    return out;
  }

  // The emscripten factory and, where fetch() cannot be used, the .wasm bytes.
  async function factoryAndBinary(dir, options) {
    if (isNode) {
      const fs = require('fs');
      // emscripten 3.1.6 would fetch() a file path under node 18+, which fails: pass the bytes.
      return {factory: require(dir + 'stiffis_core.js'),
              binary: options.wasmBinary || fs.readFileSync(dir + 'stiffis_core.wasm')};
    }
    if (typeof root.StiffisCoreModule !== 'function') await loadScript(dir + 'stiffis_core.js');
    let binary = options.wasmBinary;
    if (!binary && root.location && root.location.protocol === 'file:') {
      if (typeof root.STIFFIS_CORE_WASM_BASE64 !== 'string') {
        await loadScript(dir + 'stiffis_core_wasm.js');
      }
      binary = fromBase64(root.STIFFIS_CORE_WASM_BASE64);
    }
    return {factory: root.StiffisCoreModule, binary};
  }

  class Core {
    constructor(m) {
      this._m = m;
      this._text = m._stiffis_text_buffer();
      this._textCapacity = m._stiffis_text_capacity();
      this._in = m._stiffis_numbers_in() / 8;  // HEAPF64 indices
      this._out = m._stiffis_numbers_out() / 8;
      this._numberCapacity = m._stiffis_number_capacity();
      this._encoder = new TextEncoder();
      this._inputs = 0;
      this._outputs = 0;
    }

    // --- plumbing -------------------------------------------------------------------------
    _putText(text) {
      const bytes = this._encoder.encode(String(text));
      if (bytes.length > this._textCapacity) {
        throw new StiffisCoreError([{line: 0, column: 0, severity: 'error',
                                     message: 'text of ' + bytes.length + ' bytes is larger than ' +
                                              'the ' + this._textCapacity + '-byte limit'}]);
      }
      this._m.HEAPU8.set(bytes, this._text);
      return bytes.length;
    }
    _putNumbers(values) {
      if (values.length > this._numberCapacity) {
        throw new StiffisCoreError([{line: 0, column: 0, severity: 'error',
                                     message: 'more than ' + this._numberCapacity + ' numbers'}]);
      }
      this._m.HEAPF64.set(values, this._in);
      return values.length;
    }
    _json(pointer) { return JSON.parse(this._m.UTF8ToString(pointer)); }
    // An answer that must be ok, or a thrown StiffisCoreError.
    _checked(pointer) {
      const r = this._json(pointer);
      if (r && r.ok === false) throw new StiffisCoreError(r.diagnostics);
      return r;
    }
    _edit(pointer) {
      const r = this._json(pointer);
      return {ok: r.ok, diagnostics: r.diagnostics};
    }
    _kind(varKind) {
      if (!(varKind in VARIABLE_KINDS)) throw new TypeError("varKind must be 'input' or 'output'");
      return VARIABLE_KINDS[varKind];
    }

    // --- the API --------------------------------------------------------------------------
    // FCL or .fis by its content (or by `fileName`'s extension when given). Becomes the current
    // system only when ok; diagnostics are the loader's error, or on success the lint's warnings.
    load(text, fileName) {
      const extension = /\.(fcl|fis)$/i.exec(fileName || '');
      const format = extension ? FORMATS[extension[1].toLowerCase()] : FORMATS.auto;
      const r = this._json(this._m._stiffis_load(this._putText(text), format));
      if (r.ok) {
        this._inputs = r.model.inputs.length;
        this._outputs = r.model.outputs.length;
      }
      return {ok: r.ok, diagnostics: r.diagnostics, model: r.ok ? r.model : null,
              format: r.ok ? r.format : null};
    }
    model() { return this._checked(this._m._stiffis_model()); }
    setRuleOutput(ruleIndex, termIndex, outputIndex = 0) {
      return this._edit(this._m._stiffis_set_rule_output(ruleIndex, termIndex, outputIndex));
    }
    setTermParams(varKind, varIndex, termIndex, params) {
      const kind = this._kind(varKind);
      const count = this._putNumbers(Float64Array.from(params));
      return this._edit(this._m._stiffis_set_term_params(kind, varIndex, termIndex, count));
    }
    setRange(varKind, varIndex, min, max) {
      return this._edit(this._m._stiffis_set_range(this._kind(varKind), varIndex, min, max));
    }
    setSamples(outputIndex, n) { return this._edit(this._m._stiffis_set_samples(outputIndex, n)); }
    // The current system's text, by `stiffis convert`'s writer.
    write(format) {
      if (format !== 'fcl' && format !== 'fis') throw new TypeError("format must be 'fcl' or 'fis'");
      return this._checked(this._m._stiffis_write(FORMATS[format])).text;
    }
    // One evaluation with the rule viewer's explanation; the engine's workspace runs on between
    // calls, as in `stiffis eval` (only DEFAULT := NC outputs remember anything).
    evaluate(inputs) {
      const r = this._checked(this._m._stiffis_evaluate(this._putNumbers(Float64Array.from(inputs))));
      return {outputs: r.outputs, explain: r.explain};
    }
    // count rows of flat inputs (row-major) -> Float64Array of count x outputs, as one
    // `stiffis eval` run over CSV rows (a fresh workspace per call, or per 131072 numbers).
    evaluateMany(flatInputs, count) {
      const nIn = this._inputs;
      const nOut = this._outputs;
      if (flatInputs.length !== count * nIn) {
        throw new TypeError('evaluateMany: ' + count + ' rows of ' + nIn + ' inputs need ' +
                            count * nIn + ' numbers, got ' + flatInputs.length);
      }
      const result = new Float64Array(count * nOut);
      const rowsPerCall = Math.floor(this._numberCapacity / Math.max(nIn, nOut, 1));
      for (let first = 0; first < count; first += rowsPerCall) {
        const rows = Math.min(rowsPerCall, count - first);
        this._m.HEAPF64.set(flatInputs.subarray
                                ? flatInputs.subarray(first * nIn, (first + rows) * nIn)
                                : flatInputs.slice(first * nIn, (first + rows) * nIn),
                            this._in);
        this._checked(this._m._stiffis_evaluate_many(rows));
        result.set(this._m.HEAPF64.subarray(this._out, this._out + rows * nOut), first * nOut);
      }
      return result;
    }
    // Output over two inputs, the others at fixedInputs (one value per input; the x and y
    // entries are ignored): z[j * nx + i] at (x[i], y[j]), as `stiffis surface`.
    surface(outputIndex, xInput, yInput, fixedInputs, nx, ny) {
      this._putNumbers(Float64Array.from(fixedInputs));
      const r = this._checked(this._m._stiffis_surface(outputIndex, xInput, yInput, nx, ny));
      return {x: r.x, y: r.y, z: this._m.HEAPF64.slice(this._out, this._out + nx * ny)};
    }
    // The lint of `stiffis check`; trendsSpecText as --trends takes it (several separated by
    // blanks or ';'), '' for none.
    lint(trendsSpecText) {
      return this._checked(this._m._stiffis_lint(this._putText(trendsSpecText || ''))).findings;
    }
    // The kernel for a posture: robot a UR preset name ('ur5e', ...) or a robot file's text,
    // qDeg six angles in degrees, forceN the load in N (base frame; default the shipped
    // config's), dampingRatio for a damping input (default the shipped config's).
    kernel(robot, qDeg, forceN, dampingRatio) {
      if (qDeg.length !== 6) throw new TypeError('kernel: qDeg needs 6 angles');
      const numbers = Array.from(qDeg);
      if (forceN != null) {
        if (forceN.length !== 3) throw new TypeError('kernel: forceN needs 3 components');
        numbers.push(...forceN);
      }
      if (dampingRatio != null) numbers.push(dampingRatio);
      this._putNumbers(Float64Array.from(numbers));
      const r = this._checked(this._m._stiffis_kernel(this._putText(robot), forceN != null ? 1 : 0,
                                                      dampingRatio != null ? 1 : 0));
      delete r.ok;
      return r;
    }
    studyPostures() { return this._json(this._m._stiffis_study_postures()); }
  }

  const StiffisCore = {
    // options: {wasmBinary} to pass the .wasm bytes yourself, {baseUrl} for another folder.
    async create(options = {}) {
      const dir = options.baseUrl || here;
      const {factory, binary} = await factoryAndBinary(dir, options);
      const settings = {locateFile: (file) => dir + file};
      if (binary) settings.wasmBinary = binary;
      return new Core(await factory(settings));
    },
    StiffisCoreError,
  };

  root.StiffisCore = StiffisCore;
  if (typeof module === 'object' && module.exports) module.exports = StiffisCore;
})(typeof globalThis !== 'undefined' ? globalThis : this);
