// Contour lines of a grid by marching squares: for each level, the segments (in fractional
// grid coordinates) where the bilinear cell crosses it. z[iy * nx + ix]. Saddle cells are
// resolved by the cell's mean, as matplotlib does.
'use strict';
window.Studio = window.Studio || {};

Studio.contours = function(z, nx, ny, level) {
  const segments = [];
  const at = (ix, iy) => z[iy * nx + ix];
  // Where the edge from corner value a (at 0) to b (at 1) crosses the level.
  const cross = (a, b) => (level - a) / (b - a);
  for (let iy = 0; iy + 1 < ny; iy++) {
    for (let ix = 0; ix + 1 < nx; ix++) {
      const v0 = at(ix, iy), v1 = at(ix + 1, iy), v2 = at(ix + 1, iy + 1), v3 = at(ix, iy + 1);
      const code =
          (v0 > level ? 1 : 0) | (v1 > level ? 2 : 0) | (v2 > level ? 4 : 0) | (v3 > level ? 8 : 0);
      if (code === 0 || code === 15) continue;
      // Edge points: bottom (v0-v1), right (v1-v2), top (v3-v2), left (v0-v3).
      const e = {
        b: () => [ix + cross(v0, v1), iy],
        r: () => [ix + 1, iy + cross(v1, v2)],
        t: () => [ix + cross(v3, v2), iy + 1],
        l: () => [ix, iy + cross(v0, v3)],
      };
      const seg = (p, q) => {
        const a = e[p](), b = e[q]();
        segments.push([a[0], a[1], b[0], b[1]]);
      };
      const centreAbove = (v0 + v1 + v2 + v3) / 4 > level;
      switch (code) {
        case 1:
        case 14:
          seg('l', 'b');
          break;
        case 2:
        case 13:
          seg('b', 'r');
          break;
        case 3:
        case 12:
          seg('l', 'r');
          break;
        case 4:
        case 11:
          seg('r', 't');
          break;
        case 6:
        case 9:
          seg('b', 't');
          break;
        case 7:
        case 8:
          seg('l', 't');
          break;
        case 5:
          if (centreAbove) {
            seg('l', 't');
            seg('b', 'r');
          } else {
            seg('l', 'b');
            seg('r', 't');
          }
          break;
        case 10:
          if (centreAbove) {
            seg('l', 'b');
            seg('r', 't');
          } else {
            seg('l', 't');
            seg('b', 'r');
          }
          break;
      }
    }
  }
  return segments;
};
