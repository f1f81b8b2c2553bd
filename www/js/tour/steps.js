// The Tour's steps: each of the paper's claims in a sentence, the regime that shows it (one of
// the model's presets) and, for a comparison, the rival a ghost runs beside it at the same leg
// force and axial shift. No number the model produces is written here: the page shows what the
// model measures and words the comparison from it (tour.js). tests/e2e/claims.test.mjs runs every
// comparison as the page does (from the settled start) and checks that the claim holds and that
// each rival is fair: the sharpest steady turn its strategy makes on its slider's steps there.
// When the model changes, that test names the step whose claim or rival is stale.
//
// A step: id, preset (its id), and optionally
//   claims: the ids of the statements of `quadturn claims` (docs/claims/claims.json) the step's
//     claim stands for; the page shows the full sweep's verdict on them (claims.js), and
//     tests/e2e/claims.test.mjs checks that each id is in the file
//   rival: { controls (over the preset's), strategy (the
//     rival's strategy, whose sharpest steady turn it must be; null for the same controls
//     less one strategy), tipsOver (its next slider step up falls) }
//   and `predict`, the last step: a question and its options, the preset (`from`) whose controls
//   it sets up paused with `set` over them, and whose own turn the answer is measured against.
//   Its claim and look name that preset's bend and the set-up's leg force ({bending},
//   {propulsion}).
// A step's words are in the string tables (js/i18n/locales): tour.ID.title, tour.ID.claim,
// tour.ID.look (what to watch), tour.ID.rival (the ghost's name on the view), and the
// prediction's tour.predict.question and tour.predict.OPTION.

export const STEPS = [
  {
    id: 'straight',
    preset: 'straight',
    claims: ['straight-baseline'],
  },
  {
    id: 'slow',
    preset: 'bending-slow',
    claims: ['bending-low-speed'],
    rival: { controls: { bending: 0, 'lateral-force': 20 }, strategy: 'lateral-force' },
  },
  {
    id: 'medium',
    preset: 'lateral-force-medium',
    claims: ['lateral-force-medium-speed'],
    rival: { controls: { 'lateral-force': 0, bending: 1.05 }, strategy: 'bending', tipsOver: true },
  },
  {
    id: 'fast',
    preset: 'lateral-shift-fast',
    claims: ['lateral-shift-high-speed'],
    rival: { controls: { 'lateral-shift': 0, 'lateral-force': 170 }, strategy: 'lateral-force' },
  },
  {
    id: 'pair',
    preset: 'bending-lateral-force',
    claims: ['synergy'],
    rival: { controls: { 'lateral-force': 0 }, strategy: null },
  },
  {
    id: 'predict',
    predict: {
      options: [
        { id: 'sharper' },
        { id: 'less' },
        { id: 'fall' },
      ],
      from: 'bending-slow',
      set: { propulsion: 330 },
    },
  },
];
