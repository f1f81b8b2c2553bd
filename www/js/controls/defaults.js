// The controls the page, its embed and the <quadturn-sim> element start from: the parameter
// table's defaults (controlTable()), with 1 cm of axial shift, the regime where slow walking is
// stable (the paper's Figs. 6-7), so that a slow preset or a low propulsion walks from the start.

export const AXIAL_SHIFT_START = 1; // cm

/** The starting controls, by the table's names. */
export function startControls(rows) {
  return { ...Object.fromEntries(rows.map((r) => [r.name, r.default])), 'axial-shift': AXIAL_SHIFT_START };
}
