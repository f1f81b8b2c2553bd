// The heatmap colours: the model's table (experiments::colour in the Rust code, which the
// figures' SVGs use too), so a curvature has the same colour on the page and in the figures.
// Viridis for curvatures of one sign, RdBu (white at 0) for signed ones.

import { heatmapColour } from '../../pkg/quadturn.js';

const unpack = (c) => [(c >> 16) & 255, (c >> 8) & 255, c & 255];

/** The colour at t in [0, 1] (clamped; NaN gives the low end) as [r, g, b], 0 to 255. */
export function viridis(t) {
  return unpack(heatmapColour('sequential', t));
}

/** The colour at x in [-1, 1] (clamped; NaN gives the white centre) as [r, g, b], 0 to 255. */
export function diverging(x) {
  return unpack(heatmapColour('diverging', x));
}

/** A CSS colour for [r, g, b]. */
export function rgb([r, g, b]) {
  return `rgb(${r}, ${g}, ${b})`;
}
