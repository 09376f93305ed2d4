// Vertex colours for the two views: one colour per cluster (the core's palette, handed over by
// wasm as `clusterColors`) and the error colour map (distance to the cluster's primitive,
// blue 0 → red max, as in the paper's Fig. 1e).

/** Stops of the error colour map, from 0 (blue) to 1 (red). Also used by the CSS legend. */
export const ERROR_COLOR_STOPS = [
  [0.0, [0.12, 0.25, 0.85]],
  [0.25, [0.1, 0.7, 0.95]],
  [0.5, [0.2, 0.8, 0.35]],
  [0.75, [0.98, 0.8, 0.15]],
  [1.0, [0.86, 0.12, 0.1]],
];

export function errorColor(t, out = [0, 0, 0]) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0));
  for (let i = 1; i < ERROR_COLOR_STOPS.length; i++) {
    const [t1, c1] = ERROR_COLOR_STOPS[i];
    if (x <= t1) {
      const [t0, c0] = ERROR_COLOR_STOPS[i - 1];
      const u = (x - t0) / (t1 - t0);
      for (let k = 0; k < 3; k++) out[k] = c0[k] + (c1[k] - c0[k]) * u;
      return out;
    }
  }
  return out;
}

/** CSS linear-gradient for the legend, built from the same stops. */
export function errorLegendGradient() {
  const stops = ERROR_COLOR_STOPS.map(
    ([t, c]) => `rgb(${c.map((v) => Math.round(v * 255)).join(',')}) ${Math.round(t * 100)}%`,
  );
  return `linear-gradient(to right, ${stops.join(', ')})`;
}

/** Largest finite value of a Float32Array (0 when empty). */
export function maxFinite(values) {
  let max = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (Number.isFinite(v) && v > max) max = v;
  }
  return max;
}

const NEUTRAL_SRGB = [0.72, 0.74, 0.77];

/** three.js treats vertex colours as linear; the palette and the stops above are sRGB. */
function srgbToLinear(c) {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}
const NEUTRAL = NEUTRAL_SRGB.map(srgbToLinear);

/**
 * Fills `colors` (3 floats per corner of the non-indexed geometry, faces in input order).
 * @param {Float32Array} colors output
 * @param {Uint32Array} indices face corners (3 per face) into the welded vertices
 * @param {object|null} result segmentation from wasm, or null for the neutral grey
 * @param {{mode: 'clusters'|'error', selected: number|null, errorMax: number}} view
 */
export function fillColors(colors, indices, result, view) {
  const faceCount = indices.length / 3;
  const tmp = [0, 0, 0];
  if (!result) {
    for (let i = 0; i < colors.length; i += 3) colors.set(NEUTRAL, i);
    return;
  }
  const labels = result.faceLabels;
  const palette = result.clusterColors;
  const selected = view.selected;
  for (let f = 0; f < faceCount; f++) {
    const label = labels[f];
    const dim = selected !== null && selected !== undefined && label !== selected;
    for (let k = 0; k < 3; k++) {
      const o = (f * 3 + k) * 3;
      if (view.mode === 'error') {
        const e = result.vertexError[indices[f * 3 + k]];
        errorColor(view.errorMax > 0 ? e / view.errorMax : 0, tmp);
      } else {
        tmp[0] = palette[label * 3] / 255;
        tmp[1] = palette[label * 3 + 1] / 255;
        tmp[2] = palette[label * 3 + 2] / 255;
      }
      if (dim) {
        // Other clusters fade towards grey so that the selected one stands out.
        for (let c = 0; c < 3; c++) tmp[c] = tmp[c] * 0.25 + 0.55;
      }
      colors[o] = srgbToLinear(tmp[0]);
      colors[o + 1] = srgbToLinear(tmp[1]);
      colors[o + 2] = srgbToLinear(tmp[2]);
    }
  }
}
