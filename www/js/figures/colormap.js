// Viridis, matplotlib's perceptually uniform colour map (van der Walt and Smith): 16 stops taken
// from its 256-entry table (every 17th entry, first to last), interpolated linearly in sRGB.
// And a diverging map for signed curvature, white at 0 (ColorBrewer's RdBu).

const STOPS = [
  [68, 1, 84],
  [72, 26, 108],
  [71, 47, 125],
  [65, 68, 135],
  [57, 86, 140],
  [49, 104, 142],
  [42, 120, 142],
  [35, 136, 142],
  [31, 152, 139],
  [34, 168, 132],
  [53, 183, 121],
  [84, 197, 104],
  [122, 209, 81],
  [165, 219, 54],
  [210, 226, 27],
  [253, 231, 37],
];

/** The colour at position x (0 to stops.length - 1) between `stops`, as [r, g, b]. */
function between(stops, x) {
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const a = stops[i];
  const b = stops[i + 1];
  return [0, 1, 2].map((k) => Math.round(a[k] + (b[k] - a[k]) * f));
}

/** The colour at t in [0, 1] (clamped; NaN gives the low end) as [r, g, b], 0 to 255. */
export function viridis(t) {
  const x = Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
  return between(STOPS, x * (STOPS.length - 1));
}

// ColorBrewer's RdBu, 11 classes, from -1 (blue: right turns) to +1 (red: left turns); the
// same stops as `figures::DIVERGING` in the Rust figures, so the page and the SVG agree.
const DIVERGING = [
  [5, 48, 97],
  [33, 102, 172],
  [67, 147, 195],
  [146, 197, 222],
  [209, 229, 240],
  [247, 247, 247],
  [253, 219, 199],
  [244, 165, 130],
  [214, 96, 77],
  [178, 24, 43],
  [103, 0, 31],
];

/** The colour at x in [-1, 1] (clamped; NaN gives the white centre) as [r, g, b], 0 to 255. */
export function diverging(x) {
  const v = Number.isFinite(x) ? Math.min(1, Math.max(-1, x)) : 0;
  return between(DIVERGING, ((v + 1) / 2) * (DIVERGING.length - 1));
}

/** A CSS colour for [r, g, b]. */
export function rgb([r, g, b]) {
  return `rgb(${r}, ${g}, ${b})`;
}
