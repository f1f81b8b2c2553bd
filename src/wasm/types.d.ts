// ---------------------------------------------------------------------------------------------
// The data objects of quadturn's JS API (src/wasm/types.d.ts, placed into quadturn.d.ts by
// wasm-bindgen). Written by hand, kept in sync with what the wasm returns by tests/types/: a
// field added in Rust fails that test until it is declared here.
//
// Naming: every key is camelCase, except where a control is named: control objects (Controls)
// are keyed by the parameter table's names ("lateral-force"), as setControl takes them. Values
// are as the model writes them (a FailureReason such as "support_lost" is data).
// Units are the paper's CGS: cm, g, s, dyn (g cm/s^2), rad. Positive turning values, curvatures
// and y turn left; the world frame has x along the start's heading and y to its left.
// ---------------------------------------------------------------------------------------------

/** The five controls, by the parameter table's names (`quadturn run --lateral-force`). */
export interface Controls {
  /** Propulsion force F0 of each stance limb (dyn), [10, 2000]. */
  propulsion: number;
  /** Body bending delta between the front and rear segments (rad), [-2, 2]; positive turns left. */
  bending: number;
  /** Lateral force F_lat on each stance forelimb (dyn), [-500, 500]; positive turns left. */
  'lateral-force': number;
  /** Lateral shift s of the touchdowns (cm), (-1, 1); positive turns left. */
  'lateral-shift': number;
  /** Axial (posterior) shift a of the touchdowns (cm), [0, 2]. */
  'axial-shift': number;
}

/** A control's name: the parameter table's. */
export type ControlName = keyof Controls;

/** A parameter's name in the table: a control, a body parameter (Table 1) or the step. */
export type ParamName = ControlName | 'length' | 'height' | 'half-width' | 'max-displacement' | 'mass' | 'friction' | 'gravity' | 'dt';

/** A parameter's identifier in the model (the table's `id`; its `name` is what the API takes). */
export type ParamId = 'propulsion' | 'bending' | 'lateral_force' | 'lateral_shift' | 'axial_shift' | 'length' | 'height' | 'half_width' | 'max_displacement' | 'mass' | 'friction' | 'gravity' | 'dt';

/** One row of the parameter table: the one source of names, units, defaults and ranges. */
export interface ParamRow {
  id: ParamId;
  /** The name the API, the CLI flags and the links use. */
  name: ParamName;
  /** The paper's symbol (F0, delta, F_lat, s, a, L, ...). */
  symbol: string;
  unit: string;
  default: number;
  /** Lower bound, inclusive unless `minExclusive`. */
  min: number;
  /** Upper bound, inclusive unless `maxExclusive`. */
  max: number;
  minExclusive: boolean;
  maxExclusive: boolean;
  /** A suggested slider step, in `unit`. */
  step: number;
  group: 'controls' | 'body' | 'numerics';
  /** How the range follows the body: the table's range is Table 1's body's; `weight`, `half_width`
   * and `max_displacement` scale it with m g, h and D. */
  scaling: 'fixed' | 'weight' | 'half_width' | 'max_displacement';
  doc: string;
}

/** A control's row of the parameter table. */
export interface ControlRow extends ParamRow {
  name: ControlName;
  group: 'controls';
}

/** Body and environment, Table 1 of the paper. */
export interface Body {
  /** Body length L (cm). */
  length: number;
  /** COM height H (cm). */
  height: number;
  /** Half width h: shoulders and hips from the body axis (cm). */
  halfWidth: number;
  /** Maximal limb displacement D (cm). */
  maxDisplacement: number;
  /** Mass m (g). */
  mass: number;
  /** Viscous friction coefficient lambda (g/s). */
  friction: number;
  /** Gravitational acceleration g (cm/s^2). */
  gravity: number;
}

/** Readings of the paper's ambiguous points (docs/MODEL.md). */
export interface Variant {
  displacementReference: 'touchdown' | 'nominal_target' | 'hybrid';
  /** Share of its segment's turn by which a limb's propulsion is turned under bending: 1 the
   * segment's frame, 0 the body's (given as input, also 'segment' or 'body'). */
  bendingFrame: number;
  bendingCom: 'mass_centre' | 'apex';
}

/** Integration settings. */
export interface Numerics {
  /** RK4 step (s). */
  dt: number;
}

/** Everything a simulation reads, as `Simulation.params()` and `Outcome.params` give it. */
export interface Params {
  body: Body;
  controls: Controls;
  variant: Variant;
  numerics: Numerics;
}

/** Parameters as input: a flat object of table names (`{propulsion: 330, "half-width": 1}`)
 * or a nested one as `Params` (any part may be left out). Missing values take their defaults;
 * every value is validated. */
export type ParamsInput =
  | Partial<Record<ParamName, number>>
  | { body?: Partial<Body>; controls?: Partial<Controls>; variant?: Partial<Variant>; numerics?: Partial<Numerics> };

/** The four limbs: left fore, right fore, left hind, right hind. */
export type LimbName = 'LF' | 'RF' | 'LH' | 'RH';

/** Why the model fell: the loss of an admissible support configuration. */
export type FailureReason = 'support_lost' | 'total_load_lost' | 'com_too_low' | 'degenerate_support' | 'non_finite';

/** When and why a run failed. */
export interface Failure {
  /** Time (s). */
  time: number;
  reason: FailureReason;
  /** Limbs in stance at the failure. */
  stanceLimbs: number;
}

/** A fall in a live simulation: as `Failure`, with the reason in words. */
export interface FailureReadout extends Failure {
  text: string;
}

/** What the live readout says of the gait, by the figures' steady-turn rule over its last
 * strides (docs/MODEL.md points 12 and 13): the start-up is under way; the controls moved (or
 * the body was pushed) too few strides ago to judge; a steady straight walk; a steady turn; not
 * a steady turn (see `Unsteady`); fallen. */
export type Verdict = 'starting' | 'settling' | 'straight' | 'turning' | 'not_steady' | 'fallen';

/** Why a gait is not steady: its limbs do not step 1:1; its curvature wanders from stride to
 * stride; the straight walk at this propulsion and axial shift circles by itself; it turns on a
 * circle smaller than a quarter of its length (on the spot); its reference forelimb stopped. */
export type Unsteady = 'not_locked' | 'wandering' | 'circling' | 'spinning' | 'stalled';

/** Live measures over the last strides, a few times a second (`Simulation.readout()`). After a
 * fall every measure is null. */
export interface Readout {
  /** Simulated time (s). */
  t: number;
  /** Mean COM speed over the last three reference-forelimb strides (cm/s). */
  speed: number | null;
  /** Mean Menger curvature of the judged strides (1/cm; + left), for a steady gait only: null
   * unless `state` is 'straight' or 'turning'. */
  curvature: number | null;
  /** 1 / curvature (cm), null unless steady and curved; negative turns right. */
  radius: number | null;
  state: Verdict;
  /** Why not steady, with state 'not_steady'; else null. */
  unsteady: Unsteady | null;
  /** Stride-to-stride spread (standard deviation) of the judged strides' curvature (1/cm), once
   * judged. */
  spread: number | null;
  /** Reference-forelimb strides since the controls last moved (or a push), counted up to
   * `stridesNeeded`: the settling and measured strides a verdict needs. */
  strides: number;
  stridesNeeded: number;
  /** Reference-forelimb strides per second (Hz). */
  strideFrequency: number | null;
  /** Duty factors (stance time over stride time) by limb, as `Outcome.dutyFactors`. */
  dutyFactors: DutyFactors;
  /** Inner over outer forelimb duty factor. */
  dutyRatioFore: number | null;
  /** Inner over outer hindlimb duty factor. */
  dutyRatioHind: number | null;
  /** Limbs in stance now. */
  stanceCount: number;
  /** Where the start-up is: straight walking first, the turn ramped in, then steering. */
  stage: 'warm-up' | 'ramp' | 'steering';
  /** Who drives the controls: the sliders (setControl), a goal's pilot or a schedule. */
  mode: 'manual' | 'goal' | 'schedule';
  failure: FailureReadout | null;
  /** The controls' targets (what setControl set, or what a goal or schedule asks for). */
  target: Controls;
  /** The controls applied now (they move to the targets at a bounded rate). */
  applied: Controls;
}

/** One touchdown or liftoff (`Simulation.footfalls()`). */
export interface Footfall {
  /** Position of this event in the run's whole record: pass the last index + 1 to read on. */
  index: number;
  limb: LimbName;
  /** true: touchdown (stance begins); false: liftoff. */
  touchdown: boolean;
  /** Time (s). */
  t: number;
}

/** Offsets into the frame buffer (`Simulation.framePtr()`, a Float64Array of `length`
 * values): body values at their offset; per limb (LF, RF, LH, RH) the value at
 * `limbs + i * limbStride + offset`; x, y pairs at offset and offset + 1. Positions in cm (world
 * frame), angles in rad, forces in dyn. */
export interface FrameLayout {
  /** Time (s). */
  t: number;
  /** COM position (cm). */
  x: number;
  y: number;
  /** Heading (rad), counter-clockwise from the world x axis. */
  yaw: number;
  /** COM velocity (cm/s). */
  vx: number;
  vy: number;
  /** Yaw rate (rad/s). */
  omega: number;
  /** COM height (cm). */
  comHeight: number;
  /** Sum of the limb loads (dyn). */
  totalLoad: number;
  /** 1 once fallen, else 0. */
  failed: number;
  stanceCount: number;
  /** The two-limb inverted-pendulum force, x and y (dyn). */
  pendulum: number;
  /** The body's spine: rear, apex, front (x, y pairs, cm). */
  spine: number;
  /** Points of the support polygon (up to 4). */
  supportCount: number;
  /** The support polygon's points (x, y pairs, cm). */
  support: number;
  /** Start of the per-limb values. */
  limbs: number;
  /** Per limb: 1 in stance, 0 in swing. */
  phase: number;
  /** Per limb: the paw (x, y, cm). */
  paw: number;
  /** Per limb: where the swinging paw will land (x, y, cm). */
  target: number;
  /** Per limb: the last touchdown point (x, y, cm). */
  touchdown: number;
  /** Per limb: its load (dyn). */
  load: number;
  /** Per limb: its force on the body (x, y, dyn). */
  force: number;
  /** Per limb: time in the current phase (s). */
  phaseTime: number;
  /** Per limb: the lateral-force part of `force` (x, y, dyn). */
  lateral: number;
  /** Values per limb. */
  limbStride: number;
  /** Values in the frame buffer. */
  length: number;
  /** Capacity of the COM trace ring, in (x, y) points. */
  tracePoints: number;
}

/** A speed band (cm/s) a preset turns in: [low, high). */
export interface SpeedBand {
  low: number;
  high: number;
}

/** A regime the paper discusses, as named controls. */
export interface Preset {
  id: string;
  name: string;
  description: string;
  controls: Controls;
  /** What it shows: straight walking, or a steady left turn in this speed band. */
  regime: 'straight' | { turn: SpeedBand };
}

/** A turning strategy's name (a control's). */
export type StrategyName = 'bending' | 'lateral-force' | 'lateral-shift';

/** A turning strategy and the paper's maximum of it. */
export interface StrategyRow {
  name: StrategyName;
  title: string;
  unit: string;
  max: number;
}

/** A body the figure screen compares: Table 1's mouse scaled to `mass` by `rule`. */
export interface BodyPreset {
  id: string;
  name: string;
  /** Mass (g). */
  mass: number;
  rule: string;
  body: Body;
}

export type CourseId = 'point' | 'corner' | 'circle' | 'eight';

export interface CourseRow {
  id: CourseId;
  name: string;
  description: string;
  /** Default radius (cm) for a circle or an eight; null for the others. */
  radius: number | null;
}

/** A pilot's policy: one strategy only, the paper's speed bands, or the best configuration. */
export type PolicyId = `fixed:${StrategyName}` | 'paper' | 'best';

export interface PolicyRow {
  id: PolicyId;
  name: string;
  description: string;
}

/** What the pilot can be turning with; `tag` is the COM trace's colour index (0: no pilot). */
export interface ConfigurationRow {
  tag: number;
  id: string;
  name: string;
}

/** A step of a schedule at a time: `t` seconds after the schedule starts. */
export interface ScheduleStepAtTime {
  t: number;
  /** New values of some controls. */
  set: Partial<Controls>;
  /** Seconds over which they move linearly (0: at once). */
  ramp?: number;
}

/** A step of a schedule at a touchdown: the `count`-th of `touchdown` after the start, plus
 * `phase` (0 to 1) of that limb's stride. */
export interface ScheduleStepAtTouchdown {
  touchdown: LimbName;
  count: number;
  phase?: number;
  set: Partial<Controls>;
  ramp?: number;
}

/** Sequenced control changes (the CLI's `quadturn sequence --schedule` file). */
export interface Schedule {
  steps: (ScheduleStepAtTime | ScheduleStepAtTouchdown)[];
}

export interface ExampleSchedule {
  id: string;
  name: string;
  description: string;
  /** The controls it starts from. */
  start: Controls;
  /** The schedule as JSON text. */
  text: string;
  schedule: Schedule;
}

/** What the pilot aims at: a course laid out from the animal's pose when it is set. */
export interface GoalCommon {
  /** Default "paper". */
  policy?: PolicyId;
  /** Cruise propulsion (dyn); default: the propulsion target now. */
  cruise?: number;
  /** Slow down for sharp turns; default on except for a fixed strategy. */
  adaptSpeed?: boolean;
}
/** A point in the world frame (cm). */
export interface PointGoal extends GoalCommon {
  course: 'point';
  x: number;
  y: number;
}
/** A rounded 90-degree corner in a 40 x 40 cm arena. */
export interface CornerGoal extends GoalCommon {
  course: 'corner';
}
/** One lap of a circle, or a figure eight, of `radius` cm ([2, 100], default 20). */
export interface LoopGoal extends GoalCommon {
  course: 'circle' | 'eight';
  radius?: number;
}
export type Goal = PointGoal | CornerGoal | LoopGoal;

/** The course being followed, in the world frame (cm). */
export interface CoursePath {
  /** The path, every fourth point. */
  points: [number, number][];
  /** The arena's corners (the corner course), or null. */
  arena: [number, number][] | null;
  goal: [number, number];
}

/** The pilot's state (`Simulation.steerStatus()`). */
export interface SteerStatus {
  /** The course's label, as `quadturn steer --course` takes it ("corner", "circle:20"). */
  course: string;
  policy: PolicyId;
  /** The configuration in use (a ConfigurationRow's id), or "none" before the first choice. */
  configuration: string;
  configurationName: string;
  /** Its ConfigurationRow tag (the trace colour). */
  tag: number;
  /** The curvature the pilot aims at (1/cm). */
  desiredCurvature: number | null;
  /** Share of the course done, 0 to 1. */
  progress: number;
  /** Distance from the path (cm), for the courses with a path. */
  pathError: number | null;
  reached: boolean;
  finished: boolean;
  /** Seconds from the start of the goal to reaching it. */
  timeToGoal: number | null;
  /** Seconds since the goal was set (until it finished). */
  elapsed: number;
  /** Path error RMS and maximum so far (cm). */
  pathErrorRms: number | null;
  pathErrorMax: number | null;
  fell: boolean;
}

/** A schedule step that has applied. */
export interface AppliedStep {
  index: number;
  /** Its trigger in words ("t = 3 s", "LF touchdown 16 + 0.5 stride"). */
  trigger: string;
  /** When it triggered and when it applied, from the schedule's start (s). */
  triggerTime: number;
  at: number;
}

export interface ScheduleStatus {
  steps: number;
  applied: AppliedStep[];
  done: boolean;
}

/** Durations of the protocol's phases (s). */
export interface Protocol {
  warmup: number;
  ramp: number;
  settle: number;
  measure: number;
}

/** Duty factors by limb; null when not measured. */
export interface DutyFactors {
  LF: number | null;
  RF: number | null;
  LH: number | null;
  RH: number | null;
}

/** One value per limb, by name. */
export interface PerLimb<T> {
  LF: T;
  RF: T;
  LH: T;
  RH: T;
}

/** What one run of the protocol measured (`runProtocol`), as `quadturn run --json` (with the
 * JS API's names). Measures are null when the run failed or measured too few strides. */
export interface Outcome {
  /** No failure through the whole run. */
  stable: boolean;
  /** Why and when it failed, in words. */
  failure: string | null;
  failureDetail: Failure | null;
  /** The protocol stage it failed in. */
  failureStage: 'warmup' | 'ramp' | 'settle' | 'measure' | null;
  /** Mean COM speed in the measured window (cm/s). */
  speed: number | null;
  /** Straight-walking speed at the end of warm-up (cm/s). */
  straightSpeed: number | null;
  /** Curvature of the straight walk at the same propulsion and axial shift, measured over the
   * same window (1/cm): the turn's baseline. */
  straightCurvature: number | null;
  /** The baseline is a straight (|k| < 1e-4 /cm), gait-locked walk. */
  straightBaseline: boolean;
  /** Mean Menger curvature of consecutive reference-forelimb touchdowns (1/cm); + left. */
  curvature: number | null;
  /** Standard deviation of the stride-by-stride curvatures (1/cm). */
  curvatureSpread: number | null;
  /** Reference-forelimb strides per second (Hz). */
  strideFrequency: number | null;
  /** Each limb's strides per second in the measured window (Hz). */
  strideFrequencies: PerLimb<number | null>;
  /** Each limb's complete strides in the measured window. */
  strides: PerLimb<number>;
  /** Every limb made at least 3 strides and all four stride frequencies agree within 2%. */
  gaitLocked: boolean;
  /** Each limb's touchdown phase after the reference forelimb's, in cycles. */
  phaseLags: PerLimb<number | null>;
  /** A steady turn: stable, gait-locked, a straight baseline, and a small stride-to-stride
   * spread (docs/MODEL.md point 13). */
  steady: boolean;
  dutyFactors: DutyFactors;
  dutyRatioFore: number | null;
  dutyRatioHind: number | null;
  /** Complete reference-forelimb strides in the measured window. */
  stridesMeasured: number;
  /** Simulated time (s). */
  duration: number;
  protocol: Protocol;
  params: Params;
}

/** A heatmap panel of the figures: `kind` as `quadturn sweep` labels it ("bending",
 * "bending+lateral-force", "lateral-force-vs-lateral-shift"), n x n cells, the axial shift
 * (cm) and, for a pair, s in [0, 1]. */
export interface PanelRequest {
  kind: string;
  n: number;
  axialShift: number;
  s?: number;
  /** The body's mass (g), 10 to 4000: the body `bodies()` builds for it; Table 1's without. */
  mass?: number;
}

/** Which sweep, and which part of it, a file holds (its identity line). */
export interface SweepIdentity {
  version: string;
  /** Fingerprint of the sweep's definition (16 hex digits). */
  spec: string;
  /** "K/N": every N-th cell from the K-th. */
  shard: string;
  cells: number;
  rows: number;
  /** FNV-1a hash of the rows as CSV lines (16 hex digits); absent before they are computed. */
  digest?: string;
  /** The sweep's definition in words: `kind=... propulsion=A:B:N intensity=... axial-shift=...`
   * and `base=` for parameters off their defaults. */
  grid: string;
}

/** A panel's plan (`panelPlan`). */
export interface PanelPlan {
  kind: string;
  /** Propulsion per column (dyn). */
  propulsion: number[];
  /** Intensity per row: in the strategy's unit, or t for a pair. */
  intensity: number[];
  s: number | null;
  axialShift: number;
  /** The body the panel runs on. */
  body: Body;
  /** Its integration step (s): Table 1's, scaled by the body's time scale sqrt(H / g). */
  dt: number;
  /** Each strategy's maximum on this body (the paper's for Table 1's). */
  maxima: Record<StrategyName, number>;
  /** Straight-walking speed per dyn of propulsion (cm/s per dyn), for axis labels. */
  speedPerDyn: number;
  /** Per column, per row: the cell's turning controls (non-zero ones; positive turns left). */
  columns: Partial<Record<StrategyName, number>>[][];
  identity: SweepIdentity;
  /** The CSV header of `quadturn sweep`. */
  csvHeader: string;
}

/** One cell of a sweep. */
export interface SweepCell {
  /** Position in the sweep's order. */
  index: number;
  controls: Controls;
  /** The swept intensity (one strategy) or t (a pair). */
  intensity: number;
  s: number | null;
}

/** What one cell measured, with its row of the CLI's CSV (`panelColumn`). */
export interface CellResult {
  cell: SweepCell;
  stable: boolean;
  failure: FailureReason | null;
  /** Time of the failure (s). */
  failureTime: number | null;
  speed: number | null;
  straightSpeed: number | null;
  /** The straight baseline's curvature (1/cm), see `Outcome`. */
  straightCurvature: number | null;
  straightBaseline: boolean;
  curvature: number | null;
  curvatureSpread: number | null;
  strideFrequency: number | null;
  /** Each limb's strides per second (Hz), as `Outcome.strideFrequencies`. */
  strideFrequencies: PerLimb<number | null>;
  /** Each limb's complete strides in the measured window. */
  strides: PerLimb<number>;
  gaitLocked: boolean;
  /** A steady turn, see `Outcome.steady`. */
  steady: boolean;
  /** Duty factors by limb, as `Outcome.dutyFactors`. */
  dutyFactors: DutyFactors;
  dutyRatioFore: number | null;
  dutyRatioHind: number | null;
  /** The cell's row of `quadturn sweep`'s CSV. */
  row: string;
}
