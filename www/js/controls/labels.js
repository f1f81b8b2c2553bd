// Words for people: each control's plain label, a short hint and the paper's name for it. The
// numbers (range, step, unit, default, symbol) are not here: they come from the model's
// parameter table (controlTable()), the one source of truth.

export const TURNING = ['bending', 'lateral-force', 'lateral-shift'];

/** label: what a student reads, and word: the paper's word, shown beside it (both are in the
 * slider's name, for screen readers and searches); name: the control on its own; short: a
 * one-line hint; paper: the paper's name, with its figure; more: a sentence on what it does. */
export const CONTROL_WORDS = {
  propulsion: {
    label: 'Speed', word: 'propulsion',
    name: 'Propulsion',
    short: 'How hard each paw on the ground pushes.',
    paper: 'propulsion force',
    more: 'Every paw in stance pushes with this force along its own displacement: more force, faster walking.',
  },
  bending: {
    label: 'Bend the body', word: 'bending',
    name: 'Bending',
    short: 'Curve the spine toward the turn.',
    paper: 'body bending (Fig. 2B)',
    more: 'The shoulders and hips turn by half the angle each, so the body is curved and the paws land on a curve. The paper finds it best below 5 cm/s.',
  },
  'lateral-force': {
    label: 'Push sideways', word: 'lateral force',
    name: 'Lateral force',
    short: 'The front paws push the body toward the turn.',
    paper: 'lateral force (Fig. 2C)',
    more: 'Each front paw on the ground adds a force across the body axis. The paper finds it best at 5 to 15 cm/s.',
  },
  'lateral-shift': {
    label: 'Shift the paws', word: 'lateral shift',
    name: 'Lateral shift',
    short: 'Paws land shifted, so their push points into the turn.',
    paper: 'lateral shift (Fig. 2D)',
    more: 'The paws on the inner side land closer to the midline and the outer ones further out. The paper finds it best above 15 cm/s.',
  },
  'axial-shift': {
    label: 'Quicker steps', word: 'axial shift',
    name: 'Axial shift',
    short: 'Shorter, quicker steps; steadier turns.',
    paper: 'axial shift (Figs. 3-4, 6-7)',
    more: 'Every paw lands a little further back, which raises the stride frequency and keeps turns stable at low speed.',
  },
};

/** The plain words for the model's failure reasons (readout().failure.reason). */
export const FALL_WORDS = {
  support_lost: 'the body tipped over the edge of its support: no paw could land in time to catch it',
  total_load_lost: 'the body lifted off its two supporting paws: no weight was left on them',
  com_too_low: 'the body rolled over: it sank too low while on two paws',
  degenerate_support: 'the paws on the ground stood in one line and could not hold the body',
  non_finite: 'the simulation broke down (its numbers stopped being finite)',
};
