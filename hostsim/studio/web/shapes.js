// Membership-function shapes for drawing and dragging only: the page plots the terms and the
// engine (the wasm core) evaluates them. Names are matched loosely because the FCL and .fis
// dialects spell them differently (Triangle / trimf / trian).
'use strict';
window.Studio = window.Studio || {};

Studio.shapes = (function() {
  const canonical = {
    triangle: 'triangle',
    trian: 'triangle',
    trimf: 'triangle',
    trapezoid: 'trapezoid',
    trape: 'trapezoid',
    trapmf: 'trapezoid',
    gaussian: 'gaussian',
    gauss: 'gaussian',
    gaussmf: 'gaussian',
    gaussianproduct: 'gauss2',
    gaussian2: 'gauss2',
    gauss2mf: 'gauss2',
    gauss2: 'gauss2',
    bell: 'bell',
    gbell: 'bell',
    gbellmf: 'bell',
    sigmoid: 'sigmoid',
    sigm: 'sigmoid',
    sigmf: 'sigmoid',
    singleton: 'singleton',
    constant: 'singleton',
    discrete: 'discrete',
    points: 'discrete',
    discretemf: 'discrete',
  };
  function kind(shape) {
    return canonical[String(shape).toLowerCase().replace(/[^a-z0-9]/g, '')] || 'unknown';
  }

  // Parameter names in the model's order (FCL order: Gaussian is mean then sigma).
  const names = {
    triangle: ['a', 'b (peak)', 'c'],
    trapezoid: ['a', 'b', 'c', 'd'],
    gaussian: ['mean', 'sigma'],
    gauss2: ['mean 1', 'sigma 1', 'mean 2', 'sigma 2'],
    bell: ['center', 'width', 'slope'],
    sigmoid: ['inflection', 'slope'],
    singleton: ['value'],
  };
  function paramName(shape, i) {
    const list = names[kind(shape)];
    return list && i < list.length ? list[i] : 'p' + (i + 1);
  }

  function gauss(x, m, s) {
    const d = (x - m) / s;
    return Math.exp(-0.5 * d * d);
  }
  function membership(term, x) {
    const p = term.params;
    switch (kind(term.shape)) {
      case 'triangle': {
        const [a, b, c] = p;
        if (x < a || x > c) return 0;
        if (x === b) return 1;
        return x < b ? (b > a ? (x - a) / (b - a) : 1) : (c > b ? (c - x) / (c - b) : 1);
      }
      case 'trapezoid': {
        const [a, b, c, d] = p;
        if (x < a || x > d) return 0;
        if (x < b) return b > a ? (x - a) / (b - a) : 1;
        if (x <= c) return 1;
        return d > c ? (d - x) / (d - c) : 1;
      }
      case 'gaussian':
        return gauss(x, p[0], p[1]);
      case 'gauss2': {
        const left = x < p[0] ? gauss(x, p[0], p[1]) : 1;
        const right = x > p[2] ? gauss(x, p[2], p[3]) : 1;
        return left * right;
      }
      case 'bell':
        return 1 / (1 + Math.pow(Math.abs((x - p[0]) / p[1]), 2 * p[2]));
      case 'sigmoid':
        return 1 / (1 + Math.exp(-p[1] * (x - p[0])));
      case 'singleton':
        return 0;  // drawn as a spike by the editor
      case 'discrete': {
        for (let i = 0; i + 3 < p.length; i += 2) {
          if (x >= p[i] && x <= p[i + 2]) {
            const t = p[i + 2] > p[i] ? (x - p[i]) / (p[i + 2] - p[i]) : 0;
            return p[i + 1] + t * (p[i + 3] - p[i + 1]);
          }
        }
        return 0;
      }
      default:
        return 0;
    }
  }

  // The points a user can drag: each moves one parameter along x and sits at (x, y) on the
  // curve. `set(params, x)` returns the new parameter list for a drag to x.
  function handles(term) {
    const p = term.params;
    const at = (i, y) => ({
      x: p[i],
      y,
      set: (q, x) => {
        q = q.slice();
        q[i] = x;
        return q;
      },
      param: i
    });
    switch (kind(term.shape)) {
      case 'triangle':
        return [at(0, 0), at(1, 1), at(2, 0)];
      case 'trapezoid':
        return [at(0, 0), at(1, 1), at(2, 1), at(3, 0)];
      case 'gaussian':
        return [
          at(0, 1), {
            x: p[0] + p[1],
            y: Math.exp(-0.5),
            param: 1,
            set: (q, x) => {
              q = q.slice();
              q[1] = Math.max(Math.abs(x - q[0]), 1e-12);
              return q;
            },
          }
        ];
      case 'gauss2':
        return [at(0, 1), at(2, 1)];
      case 'bell':
        return [
          at(0, 1), {
            x: p[0] + p[1],
            y: 0.5,
            param: 1,
            set: (q, x) => {
              q = q.slice();
              q[1] = Math.max(Math.abs(x - q[0]), 1e-12);
              return q;
            },
          }
        ];
      case 'sigmoid':
        return [at(0, 0.5)];
      case 'singleton':
        return [at(0, 1)];
      default:
        return [];
    }
  }

  return {kind, paramName, membership, handles};
})();
