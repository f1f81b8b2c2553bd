// The Tour's steps: each of the paper's claims in a sentence, the regime that shows it (one of
// the model's presets) and, for a comparison, the rival a ghost runs beside it at the same leg
// force and axial shift. No number the model produces is written here: the page shows what the
// model measures and words the comparison from it (tour.js). tests/e2e/tour.test.mjs runs every
// comparison as the page does (from the settled start) and checks that the claim holds and that
// each rival is fair: the sharpest steady turn its strategy makes on its slider's steps there.
// When the model changes, that test names the step whose claim or rival is stale.
//
// A step: id, title, claim, look (what to watch), preset (its id), and optionally
//   rival: { controls (over the preset's), label (the ghost's name on the view), strategy (the
//     rival's strategy, whose sharpest steady turn it must be; null for the same controls
//     less one strategy), tipsOver (its next slider step up falls) }
//   and `predict`, the last step: a question and its options, the preset (`from`) whose controls
//   it sets up paused with `set` over them, and whose own turn the answer is measured against.
//   Its claim and look are functions of that preset's and the set-up controls.

export const STEPS = [
  {
    id: 'straight',
    preset: 'straight',
    title: 'Walking needs no steering',
    claim: 'With the same push on both sides the model walks straight: each leg switches between stance and swing by itself, on the load it carries and how far it has stretched.',
    look: 'The path stays a straight line, the state reads "Walking straight" and the curvature 0.',
  },
  {
    id: 'slow',
    preset: 'bending-slow',
    title: 'Slow: bend the body',
    claim: 'Below about 5 cm/s, curving the body gives the sharpest turns of the three strategies (the paper\'s Figs. 5 to 8).',
    look: 'The model bends its body; the ghost pushes sideways instead, at the same leg force, as hard as it can and still turn steadily.',
    rival: { controls: { bending: 0, 'lateral-force': 20 }, label: 'ghost: push sideways', strategy: 'lateral-force' },
  },
  {
    id: 'medium',
    preset: 'lateral-force-medium',
    title: 'Medium speed: push sideways',
    claim: 'From 5 to 15 cm/s a sideways force from the front paws turns best; bending the body, which wins at low speed, tips the body over before it turns as sharply.',
    look: 'The model pushes sideways; the ghost bends its body as far as it can at this leg force without falling (a little more tips it over).',
    rival: { controls: { 'lateral-force': 0, bending: 0.3 }, label: 'ghost: bend the body', strategy: 'bending', tipsOver: true },
  },
  {
    id: 'fast',
    preset: 'lateral-shift-fast',
    title: 'Fast: shift where the paws land',
    claim: 'Above about 15 cm/s, landing the paws shifted toward one side of the body turns best: it widens the support on the outside of the turn, against rolling over.',
    look: 'The model\'s paws land shifted for a left turn: the inner (left) ones nearer the midline, the outer ones further out. The ghost pushes sideways as hard as it can here and still turn steadily.',
    rival: { controls: { 'lateral-shift': 0, 'lateral-force': 170 }, label: 'ghost: push sideways', strategy: 'lateral-force' },
  },
  {
    id: 'pair',
    preset: 'bending-lateral-force',
    title: 'Two at once',
    claim: 'Bending with a little lateral force turns sharper than the same bend alone (the paper\'s Fig. 9A). In this model a stronger bend alone gets as sharp: the pair fills the gaps between the strategies rather than beating the best of them (docs/REPRODUCTION.md).',
    look: 'The model bends and pushes a little sideways; the ghost makes the same bend without the push.',
    rival: { controls: { 'lateral-force': 0 }, label: 'ghost: the same bend alone', strategy: null },
  },
  {
    id: 'predict',
    title: 'Your turn: predict, then press Play',
    claim: ({ from, controls }) => `At low speed a bend of ${from.bending} rad turned the model sharply. Now the same bend at a medium leg force, ${controls.propulsion} dyn, as in the step on medium speed. Decide what the model will do, then press Play under the view.`,
    look: () => 'Choose an answer first. The model waits at its start, paused.',
    predict: {
      question: 'With the same bend at medium speed, the model will',
      options: [
        { id: 'sharper', text: 'turn as sharply as at low speed, or more' },
        { id: 'less', text: 'turn, but less sharply' },
        { id: 'fall', text: 'tip over' },
      ],
      from: 'bending-slow',
      set: { propulsion: 330 },
    },
  },
];
