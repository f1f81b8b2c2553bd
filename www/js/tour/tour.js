// A short guided tour of the paper's claims, one preset per step: the claim in a sentence,
// what to look at, and a button that puts the model in that regime. The regimes' numbers are
// the model's presets (presets()); only the words are here.

const STEPS = [
  {
    preset: 'straight',
    title: 'Walking needs no steering',
    claim: 'With the same push on both sides the model walks straight: each leg switches between stance and swing by itself, on the load it carries and how far it has stretched.',
  },
  {
    preset: 'bending-slow',
    title: 'Slow: bend the body',
    claim: 'Below about 5 cm/s, curving the body gives the sharpest turns of the three strategies (the paper\'s Figs. 5 to 8).',
  },
  {
    preset: 'lateral-force-medium',
    title: 'Medium speed: push sideways',
    claim: 'From 5 to 15 cm/s a sideways force from the front paws turns best; bending alone would tip the body over at this speed.',
  },
  {
    preset: 'lateral-shift-fast',
    title: 'Fast: shift where the paws land',
    claim: 'Above about 15 cm/s, landing the paws shifted to one side turns best: it widens the support on the outside of the turn, against rolling over.',
  },
  {
    preset: 'bending-lateral-force',
    title: 'Two at once',
    claim: 'Bending with a little lateral force turns sharper than the same bend alone (the paper\'s Fig. 9A). In this model a stronger bend alone gets as sharp: the pair fills the gaps between the strategies rather than beating the best of them (docs/REPRODUCTION.md).',
  },
];

export class Tour {
  /**
   * @param {HTMLElement} root the tour's panel
   * @param {object} o presets (the model's list); show(preset) puts the model in that regime
   *   from a reset
   */
  constructor(root, { presets, show }) {
    this.$ = (id) => root.querySelector(`#${id}`);
    this.steps = STEPS.map((s) => ({ ...s, regime: presets.find((p) => p.id === s.preset) })).filter((s) => s.regime);
    this.show = show;
    this.i = 0;
    this.$('tour-prev').addEventListener('click', () => this.go(this.i - 1));
    this.$('tour-next').addEventListener('click', () => this.go(this.i + 1));
    this.$('tour-show').addEventListener('click', () => {
      const s = this.steps[this.i];
      this.show(s.regime);
      this.$('tour-result').textContent = `${s.regime.name}: watch the speed and the curvature under the view.`;
    });
    this.go(0);
  }

  go(i) {
    this.i = Math.max(0, Math.min(this.steps.length - 1, i));
    const s = this.steps[this.i];
    this.$('tour-count').textContent = `Step ${this.i + 1} of ${this.steps.length}`;
    this.$('tour-title').textContent = s.title;
    this.$('tour-claim').textContent = s.claim;
    this.$('tour-watch').textContent = `What to look for: ${s.regime.description}`;
    this.$('tour-result').textContent = '';
    this.$('tour-prev').disabled = this.i === 0;
    this.$('tour-next').disabled = this.i === this.steps.length - 1;
  }
}
