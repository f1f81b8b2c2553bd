//! The paper's protocol: reach steady straight walking at the chosen propulsion, ramp the
//! turning asymmetry in over several strides, let it settle, then measure.

use crate::model::dynamics::{Failure, Simulation, Stats};
use crate::model::geometry::Limb;
use crate::model::limbs::LimbEvent;
use crate::model::metrics::{duty_ratios, mean_and_spread, measure_window, steady_curvature, straight_walk, Steadiness};
use crate::model::params::{Body, Controls, ParamError, Params};
use serde::{Deserialize, Serialize};

/// Durations of the protocol's phases (s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Protocol {
    /// Straight walking with the axial shift on and no turning asymmetry.
    pub warmup: f64,
    /// The asymmetry grows linearly from zero to its full value.
    pub ramp: f64,
    /// Full asymmetry, not yet measured: the transient decays.
    pub settle: f64,
    /// Full asymmetry, measured.
    pub measure: f64,
}

/// Interval (s) at which the protocol updates the ramped controls, for the mouse of Table 1 (see
/// [`control_period`]); the interactive runs (page, pilot, schedules) tick at this interval.
pub const CONTROL_PERIOD: f64 = 0.01;

/// The protocol's control tick for this body: `CONTROL_PERIOD` scaled by the body's time scale
/// sqrt(L / g) against Table 1's, so that a geometrically similar body sees the same input at
/// the same dimensionless times (exactly `CONTROL_PERIOD` for Table 1's body).
pub fn control_period(body: &Body) -> f64 {
    let table = Body::default();
    CONTROL_PERIOD * ((body.length / body.gravity) / (table.length / table.gravity)).sqrt()
}

/// The protocol's phase lengths in strides of the model's straight-walking stride period
/// (`estimated_stride_period`). The default is 8, 6, 4 and 8; a confirmation lengthens the
/// settle phase (`confirm`), and `quadturn run` and `sweep` take each as an option.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strides {
    /// Straight walking with the axial shift on and no turning asymmetry.
    pub warmup: f64,
    /// The asymmetry ramped in.
    pub ramp: f64,
    /// Full asymmetry, not yet measured.
    pub settle: f64,
    /// Full asymmetry, measured.
    pub measure: f64,
}

impl Default for Strides {
    fn default() -> Self {
        Strides { warmup: 8.0, ramp: 6.0, settle: 4.0, measure: 8.0 }
    }
}

/// Largest length of one phase, in strides.
pub const MAX_STRIDES: f64 = 10_000.0;

impl Strides {
    pub fn is_default(&self) -> bool {
        *self == Strides::default()
    }

    pub fn total(&self) -> f64 {
        self.warmup + self.ramp + self.settle + self.measure
    }

    /// The same phases with the settle phase `factor` times as long (the ramp, and so its rate,
    /// unchanged).
    pub fn with_settle_times(&self, factor: f64) -> Strides {
        Strides { settle: self.settle * factor, ..*self }
    }

    /// Each phase a number of strides in [0, MAX_STRIDES]; the measured window at least 3 (a
    /// locked gait needs 3 strides of every limb in it).
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v, lo) in [
            ("warmup-strides", self.warmup, 0.0),
            ("ramp-strides", self.ramp, 0.0),
            ("settle-strides", self.settle, 0.0),
            ("measure-strides", self.measure, 3.0),
        ] {
            if !(v.is_finite() && (lo..=MAX_STRIDES).contains(&v)) {
                return Err(ParamError::new(name, v, format!("[{lo}, {MAX_STRIDES}] strides")));
            }
        }
        Ok(())
    }
}

/// Strides in the default protocol, and their split, for the CLI's help.
pub const DEFAULT_STRIDES: f64 = 26.0;
pub const STRIDES_TEXT: &str = "8, 6, 4, 8";

impl Protocol {
    /// Phases long enough for the gait at these parameters, from the stride period the model
    /// shows in straight walking: about 230 (D - a) / (5 cm) / F0 seconds (docs/MODEL.md).
    pub fn for_params(p: &Params) -> Protocol {
        Protocol::in_strides(p, &Strides::default())
    }

    /// Phases of `strides` strides each at these parameters.
    pub fn in_strides(p: &Params, strides: &Strides) -> Protocol {
        let stride = estimated_stride_period(p);
        Protocol {
            warmup: strides.warmup * stride,
            ramp: strides.ramp * stride,
            settle: strides.settle * stride,
            measure: strides.measure * stride,
        }
    }

    pub fn total(&self) -> f64 {
        self.warmup + self.ramp + self.settle + self.measure
    }

    /// The same proportions stretched or shrunk to a total of `duration` seconds.
    pub fn scaled_to(&self, duration: f64) -> Result<Protocol, ParamError> {
        let range = "(0, 100000] s";
        if !(duration.is_finite() && duration > 0.0 && duration <= 1e5) {
            return Err(ParamError::new("duration", duration, range.into()));
        }
        let k = duration / self.total();
        Ok(Protocol { warmup: self.warmup * k, ramp: self.ramp * k, settle: self.settle * k, measure: self.measure * k })
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [("warmup", self.warmup), ("ramp", self.ramp), ("settle", self.settle), ("measure", self.measure)] {
            let ok = (0.0..=1e5).contains(&v);
            if !ok || (name == "measure" && v <= 0.0) {
                let range = if name == "measure" { "(0, 100000] s" } else { "[0, 100000] s" };
                return Err(ParamError::new(name, v, range.into()));
            }
        }
        Ok(())
    }

    /// Gain of the turning asymmetry at time t: 0 in warm-up, a linear ramp, then 1.
    pub fn gain(&self, t: f64) -> f64 {
        if t <= self.warmup {
            0.0
        } else if self.ramp <= 0.0 || t >= self.warmup + self.ramp {
            1.0
        } else {
            (t - self.warmup) / self.ramp
        }
    }

    /// Start of the measured window (s).
    pub fn measure_start(&self) -> f64 {
        self.warmup + self.ramp + self.settle
    }

    /// What a warm-up for a body of this size depends on (`warm_up_from`): the warm-up phase
    /// alone (ramp, settle and measure 0) when the rest is long enough not to cut its control
    /// ticks short, nor to keep any of its footfalls as measured; else the whole protocol. Two
    /// protocols with the same warm-up part have the same warm-up, bit for bit: a long-settle
    /// confirmation starts from the warm-up of the cell it confirms.
    pub fn warm_up_part(&self, body: &Body) -> Protocol {
        let tick = control_period(body);
        let on = |k: u64| self.gain(0.5 * (k as f64 * tick + (k + 1) as f64 * tick)) != 0.0;
        // The first control tick with the asymmetry on, with no tick cut at the end: the
        // warm-up stops there. The gain is 0 up to the warm-up's end and not after.
        let mut k = (self.warmup / tick - 0.5).max(0.0).floor() as u64;
        while k > 0 && on(k - 1) {
            k -= 1;
        }
        while !on(k) {
            k += 1;
        }
        if (k + 1) as f64 * tick <= self.total() && (k as f64 * tick) < self.measure_start() {
            Protocol { warmup: self.warmup, ramp: 0.0, settle: 0.0, measure: 0.0 }
        } else {
            *self
        }
    }
}

/// The model's straight-walking stride period at these parameters (s), fitted to runs of this
/// implementation: speed about 2.97 F0 / lambda (0.0297 cm/s per dyn for Table 1's lambda),
/// stride length about 1.36 (D - a), written 6.8 (D - a) / 5 cm.
pub fn estimated_stride_period(p: &Params) -> f64 {
    let b = &p.body;
    let travel = (b.max_displacement - p.controls.axial_shift) / 5.0;
    let speed = 0.0297 * p.controls.propulsion * (100.0 / b.friction);
    6.8 * travel / speed
}

/// Phase of the protocol.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    Warmup,
    Ramp,
    Settle,
    Measure,
}

impl Stage {
    pub fn name(self) -> &'static str {
        match self {
            Stage::Warmup => "warm-up",
            Stage::Ramp => "ramp",
            Stage::Settle => "settle",
            Stage::Measure => "measurement",
        }
    }
}

impl Protocol {
    pub fn stage(&self, t: f64) -> Stage {
        if t < self.warmup {
            Stage::Warmup
        } else if t < self.warmup + self.ramp {
            Stage::Ramp
        } else if t < self.measure_start() {
            Stage::Settle
        } else {
            Stage::Measure
        }
    }
}

/// One value per limb, by limb name (the JSON shape of per-limb measures).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct PerLimb<T> {
    pub LF: T,
    pub RF: T,
    pub LH: T,
    pub RH: T,
}

impl<T: Copy> PerLimb<T> {
    /// From values in limb order LF, RF, LH, RH.
    pub fn from_array(v: [T; 4]) -> PerLimb<T> {
        PerLimb { LF: v[Limb::LF.index()], RF: v[Limb::RF.index()], LH: v[Limb::LH.index()], RH: v[Limb::RH.index()] }
    }
    /// In limb order LF, RF, LH, RH.
    pub fn to_array(&self) -> [T; 4] {
        [self.LF, self.RF, self.LH, self.RH]
    }
}

/// Duty factors by limb name.
pub type DutyFactors = PerLimb<Option<f64>>;

/// What one run of the protocol measured. Measured values are None (JSON null) when the run
/// failed or the window held too few strides to measure them.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// No failure through the whole run.
    pub stable: bool,
    /// Why and when it failed.
    pub failure: Option<String>,
    pub failure_detail: Option<Failure>,
    /// The protocol stage in which it failed.
    pub failure_stage: Option<Stage>,
    /// Mean COM speed in the measured window (cm/s).
    pub speed: Option<f64>,
    /// Straight-walking speed at the end of warm-up (cm/s), also for runs that fail later.
    pub straight_speed: Option<f64>,
    /// Curvature of the straight walk at this propulsion and axial shift, run through the same
    /// protocol from the same warm-up and measured over the same window (1/cm): the baseline a
    /// turn starts from, which the paper's model walks straight. For a straight run, its own.
    pub straight_curvature: Option<f64>,
    /// That straight walk is stable, gait-locked and within `metrics::STRAIGHT_TOLERANCE` of
    /// straight. Without that, a turn measured from this baseline does not count
    /// (`metrics::steady_curvature`).
    pub straight_baseline: bool,
    /// Mean Menger curvature of consecutive LF touchdowns in the window (RF for right turns)
    /// (1/cm).
    pub curvature: Option<f64>,
    /// Standard deviation of those stride-by-stride curvatures (1/cm).
    pub curvature_spread: Option<f64>,
    /// LF (right turns: RF) strides per second (Hz).
    pub stride_frequency: Option<f64>,
    /// Each limb's strides per second over the measured window (Hz).
    pub stride_frequencies: PerLimb<Option<f64>>,
    /// Each limb's complete strides in the measured window.
    pub strides: PerLimb<usize>,
    /// Every limb completes at least 3 strides in the window and the four stride frequencies
    /// agree within 2%: a walking gait, locked 1:1 (`metrics::Gait`).
    pub gait_locked: bool,
    /// Each limb's touchdown after the reference limb's (LF; RF for right turns), as a fraction
    /// of the reference stride.
    pub phase_lags: PerLimb<Option<f64>>,
    /// Stable, gait-locked and within the spread rule: a turn that counts
    /// (`metrics::steady_curvature`).
    pub steady: bool,
    pub duty_factors: DutyFactors,
    /// Inner over outer forelimb duty factor (inner = the side of the measured turn).
    pub duty_ratio_fore: Option<f64>,
    /// Inner over outer hindlimb duty factor.
    pub duty_ratio_hind: Option<f64>,
    /// Complete LF (right turns: RF) strides in the measured window.
    pub strides_measured: usize,
    /// Simulated time (s).
    pub duration: f64,
    pub protocol: Protocol,
    pub params: Params,
    /// Every touchdown and liftoff of the run, for footfall diagrams.
    #[serde(skip)]
    pub footfalls: Vec<LimbEvent>,
    /// Integration work done.
    #[serde(skip)]
    pub stats: Stats,
}

impl Outcome {
    /// The curvature of a steady turn (`metrics::steady_curvature`); None otherwise.
    pub fn steady_curvature(&self) -> Option<f64> {
        self.curvature.filter(|_| self.steady)
    }
}

/// Which footfalls a run keeps in its outcome (and in memory while it runs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Footfalls {
    /// Every touchdown and liftoff (for footfall diagrams).
    #[default]
    All,
    /// Only those the outcome's measures read: the second half of the warm-up and the
    /// measured window. A long run then holds little more than its window in memory.
    Measured,
    /// Only the measured window: all a straight baseline reads.
    Window,
}

impl Footfalls {
    fn keeps(self, t: f64, protocol: &Protocol) -> bool {
        match self {
            Footfalls::All => true,
            Footfalls::Measured => t >= protocol.measure_start() || (t >= 0.5 * protocol.warmup && t <= protocol.warmup),
            Footfalls::Window => t >= protocol.measure_start(),
        }
    }
}

/// Footfalls a run holds before it first drops those it does not keep.
const FOOTFALLS_HELD: usize = 4096;

/// Drops the footfalls a run does not keep each time its record has doubled, so that the work
/// stays linear in the run's length.
struct Pruner {
    keep: Footfalls,
    threshold: usize,
}

impl Pruner {
    fn new(keep: Footfalls) -> Pruner {
        Pruner { keep, threshold: FOOTFALLS_HELD }
    }

    fn prune(&mut self, sim: &mut Simulation, protocol: &Protocol) {
        if self.keep != Footfalls::All && sim.events().len() > self.threshold {
            sim.retain_events(|e| self.keep.keeps(e.t, protocol));
            self.threshold = FOOTFALLS_HELD.max(2 * sim.events().len());
        }
    }
}

/// A check the protocol's loops poll once per control tick, from any thread: true stops the run
/// where it is (a caller's interruption, such as Ctrl-C in Python).
pub type Stop<'a> = &'a (dyn Fn() -> bool + Sync);

/// The check of a run nobody stops.
pub const NEVER: Stop<'static> = &|| false;

/// Run the protocol at these parameters, keeping every footfall. With a turning asymmetry, the
/// straight walk at the same propulsion and axial shift is finished from the same warm-up too:
/// it is the baseline the turn is judged against (`Outcome::straight_baseline`); natively it
/// runs beside the turn on a second thread.
pub fn run(params: &Params, protocol: &Protocol) -> Result<Outcome, ParamError> {
    run_keeping(params, protocol, Footfalls::All)
}

/// [`run`], keeping the footfalls `keep` names. The measures are the same either way.
pub fn run_keeping(params: &Params, protocol: &Protocol, keep: Footfalls) -> Result<Outcome, ParamError> {
    run_until(params, protocol, keep, NEVER)
}

/// [`run`], polling `stop` once per control tick: None when it said stop (the run cut short).
pub fn run_cancellable(params: &Params, protocol: &Protocol, stop: Stop) -> Result<Option<Outcome>, ParamError> {
    let outcome = run_until(params, protocol, Footfalls::All, stop)?;
    Ok((!stop()).then_some(outcome))
}

fn run_until(params: &Params, protocol: &Protocol, keep: Footfalls, stop: Stop) -> Result<Outcome, ParamError> {
    let warm = warm_up_until(params, params.controls.turn_sign(), protocol, keep, stop)?;
    if params.controls.is_straight() {
        return Ok(outcome(simulate_until(warm, params, protocol, keep, stop), params, protocol, None));
    }
    let straight_params = straight(params);
    let mut straight_warm = warm.clone();
    Pruner { keep: Footfalls::Window, threshold: 0 }.prune(&mut straight_warm.sim, protocol);
    let (baseline, turn) = both(
        || Baseline::of(&simulate_until(straight_warm, &straight_params, protocol, Footfalls::Window, stop), params.controls.turn_sign(), protocol),
        || simulate_until(warm, params, protocol, keep, stop),
    );
    Ok(outcome(turn, params, protocol, Some(baseline)))
}

/// `a` and `b`, natively on two threads (a single run has nothing else to share the cores with).
#[cfg(not(target_arch = "wasm32"))]
fn both<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    std::thread::scope(|scope| {
        let a = scope.spawn(a);
        let b = b();
        (a.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)), b)
    })
}

#[cfg(target_arch = "wasm32")]
fn both<A, B>(a: impl FnOnce() -> A, b: impl FnOnce() -> B) -> (A, B) {
    (a(), b())
}

/// Runs of the default protocol at several controls that share propulsion and axial shift, with
/// one warm-up for all of them: the warm-up depends only on propulsion, axial shift, body,
/// numerics and the turn direction (the asymmetry is still zero), so each outcome is bit for bit
/// what [`run`] gives alone. Controls turning right get their own (mirror-image) warm-up, and
/// each side its own straight baseline.
pub fn run_shared(base: &Params, controls: &[Controls]) -> Result<Vec<Outcome>, ParamError> {
    let Some(first) = controls.first() else { return Ok(Vec::new()) };
    let p0 = Params { controls: *first, ..*base };
    let proto = Protocol::for_params(&p0);
    let mut out = Vec::with_capacity(controls.len());
    let mut warm: [Option<WarmedUp>; 2] = [None, None];
    let mut baselines: [Option<Baseline>; 2] = [None, None];
    for c in controls {
        let p = Params { controls: *c, ..*base };
        p.validate()?;
        if c.propulsion != first.propulsion || c.axial_shift != first.axial_shift {
            return Err(ParamError::new("propulsion", c.propulsion, "one propulsion and axial shift per group".into()));
        }
        let side = usize::from(c.turn_sign() < 0.0);
        let w = match &warm[side] {
            Some(w) => w.clone(),
            None => warm[side].insert(warm_up(&p, &proto)?).clone(),
        };
        let o = if c.is_straight() {
            finish(w, &p, &proto, None, Footfalls::All)
        } else {
            let b = match baselines[side] {
                Some(b) => b,
                None => *baselines[side].insert(Baseline::of(&simulate(w.clone(), &straight(&p), &proto, Footfalls::Window), c.turn_sign(), &proto)),
            };
            finish(w, &p, &proto, Some(b), Footfalls::All)
        };
        out.push(o);
    }
    Ok(out)
}

/// The same parameters with no turning asymmetry: the straight walk a turn starts from.
pub fn straight(p: &Params) -> Params {
    Params { controls: p.controls.with_asymmetry_gain(0.0), ..*p }
}

/// What a turn takes from its straight baseline: the straight walk's curvature, measured at the
/// turn's reference limb, and whether it is a straight, locked walk (`metrics::straight_walk`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Baseline {
    pub curvature: Option<f64>,
    pub straight: bool,
}

impl Baseline {
    /// From the straight walk finished from a turn's warm-up (`sim`), for a turn of sign
    /// `turn_sign` (its reference limb: LF for a left turn, RF for a right one).
    pub fn of(sim: &Simulation, turn_sign: f64, protocol: &Protocol) -> Baseline {
        if sim.failure().is_some() {
            return Baseline { curvature: None, straight: false };
        }
        let reference = if turn_sign < 0.0 { Limb::RF } else { Limb::LF };
        let window = measure_window(sim.events(), reference, protocol.measure_start(), protocol.total());
        Baseline {
            curvature: window.as_ref().and_then(|w| mean_and_spread(&w.curvatures)).map(|(k, _)| k),
            straight: window.is_some_and(|w| straight_walk(&w)),
        }
    }
}

/// Curvature is measured at LF touchdowns (Methods), at RF for the mirror-image right turn.
fn reference_limb(c: &Controls) -> Limb {
    if c.turn_sign() < 0.0 {
        Limb::RF
    } else {
        Limb::LF
    }
}

/// A simulation at the end of the protocol's warm-up: the last control tick whose asymmetry
/// gain is still zero. It depends only on propulsion, axial shift, body, numerics and the turn
/// direction, so every intensity of a sweep can start from one copy of it.
#[derive(Clone, Debug)]
pub struct WarmedUp {
    sim: Simulation,
    next_tick: u64,
}

impl WarmedUp {
    /// The integration work of the warm-up.
    pub fn stats(&self) -> Stats {
        self.sim.stats()
    }
}

fn ticks(protocol: &Protocol, tick: f64) -> u64 {
    (protocol.total() / tick).ceil() as u64
}

fn tick_span(k: u64, protocol: &Protocol, tick: f64) -> (f64, f64) {
    (k as f64 * tick, ((k + 1) as f64 * tick).min(protocol.total()))
}

/// Straight walking through the warm-up, keeping every footfall.
pub fn warm_up(params: &Params, protocol: &Protocol) -> Result<WarmedUp, ParamError> {
    warm_up_keeping(params, protocol, Footfalls::All)
}

fn warm_up_keeping(params: &Params, protocol: &Protocol, keep: Footfalls) -> Result<WarmedUp, ParamError> {
    warm_up_from(params, params.controls.turn_sign(), protocol, keep)
}

/// Straight walking through the warm-up at `params` (their turning asymmetry is not applied
/// yet), from the starting stagger of a turn of sign `turn_sign` (< 0: the mirror image), keeping
/// the footfalls `keep` names.
pub fn warm_up_from(params: &Params, turn_sign: f64, protocol: &Protocol, keep: Footfalls) -> Result<WarmedUp, ParamError> {
    warm_up_until(params, turn_sign, protocol, keep, NEVER)
}

fn warm_up_until(params: &Params, turn_sign: f64, protocol: &Protocol, keep: Footfalls, stop: Stop) -> Result<WarmedUp, ParamError> {
    params.validate()?;
    protocol.validate()?;
    let start = Params { controls: params.controls.with_asymmetry_gain(0.0), ..*params };
    let mut sim = Simulation::with_start(&start, turn_sign)?;
    let mut k = 0;
    let tick = control_period(&params.body);
    let mut pruner = Pruner::new(keep);
    while k < ticks(protocol, tick) && sim.failure().is_none() && !stop() {
        let (t0, t1) = tick_span(k, protocol, tick);
        if protocol.gain(0.5 * (t0 + t1)) != 0.0 {
            break;
        }
        sim.advance(t1 - sim.time());
        pruner.prune(&mut sim, protocol);
        k += 1;
    }
    Ok(WarmedUp { sim, next_tick: k })
}

/// The rest of the protocol from a warm-up made for these parameters; `baseline` is the straight
/// walk's verdict for a turn, None for a straight walk (its own baseline).
pub fn finish(warm: WarmedUp, params: &Params, protocol: &Protocol, baseline: Option<Baseline>, keep: Footfalls) -> Outcome {
    outcome(simulate(warm, params, protocol, keep), params, protocol, baseline)
}

/// The simulation through the rest of the protocol from a warm-up made for these parameters.
pub fn simulate(warm: WarmedUp, params: &Params, protocol: &Protocol, keep: Footfalls) -> Simulation {
    simulate_until(warm, params, protocol, keep, NEVER)
}

fn simulate_until(warm: WarmedUp, params: &Params, protocol: &Protocol, keep: Footfalls, stop: Stop) -> Simulation {
    let WarmedUp { mut sim, next_tick } = warm;
    let mut pruner = Pruner::new(keep);
    let full = params.controls;
    let mut gain = 0.0;
    // The ramp moves in ticks of CONTROL_PERIOD, whatever the integration step, so runs at
    // different steps see the same input and converge to the same answer.
    let tick = control_period(&params.body);
    for k in next_tick..ticks(protocol, tick) {
        if sim.failure().is_some() || stop() {
            break;
        }
        let (t0, t1) = tick_span(k, protocol, tick);
        let g = protocol.gain(0.5 * (t0 + t1));
        if g != gain {
            gain = g;
            sim.apply_controls(full.with_asymmetry_gain(g));
        }
        sim.advance(t1 - sim.time());
        pruner.prune(&mut sim, protocol);
    }
    sim
}

/// What a simulation that ran the protocol measured; `baseline` as for [`finish`].
pub fn outcome(mut sim: Simulation, params: &Params, protocol: &Protocol, baseline: Option<Baseline>) -> Outcome {
    let events = sim.events();
    let failure = sim.failure();
    let reference = reference_limb(&params.controls);
    let straight = measure_window(events, reference, 0.5 * protocol.warmup, protocol.warmup).map(|m| m.speed);
    let window = if failure.is_none() { measure_window(events, reference, protocol.measure_start(), protocol.total()) } else { None };
    let (curv, spread) = match window.as_ref().and_then(|w| mean_and_spread(&w.curvatures)) {
        Some((c, s)) => (Some(c), Some(s)),
        None => (None, None),
    };
    let duty = window.as_ref().map(|w| w.duty_factors).unwrap_or([None; 4]);
    let (fore, hind) = match curv {
        Some(c) => duty_ratios(&duty, c),
        None => (None, None),
    };
    let gait = window.as_ref().map(|w| w.gait);
    let gait_locked = gait.is_some_and(|g| g.locked);
    // A straight walk is its own baseline.
    let Baseline { curvature: straight_curvature, straight: straight_baseline } =
        baseline.unwrap_or(Baseline { curvature: curv, straight: window.as_ref().is_some_and(straight_walk) });
    let steady = steady_curvature(Steadiness { stable: failure.is_none(), gait_locked, straight_baseline, curvature: curv, spread }).is_some();
    Outcome {
        stable: failure.is_none(),
        failure: failure.map(|f| f.to_string()),
        failure_detail: failure,
        failure_stage: failure.map(|f| protocol.stage(f.time)),
        speed: window.as_ref().map(|w| w.speed),
        straight_speed: straight,
        straight_curvature,
        straight_baseline,
        curvature: curv,
        curvature_spread: spread,
        stride_frequency: window.as_ref().map(|w| w.stride_frequency),
        stride_frequencies: PerLimb::from_array(gait.map_or([None; 4], |g| g.stride_frequencies)),
        strides: PerLimb::from_array(gait.map_or([0; 4], |g| g.strides)),
        gait_locked,
        phase_lags: PerLimb::from_array(window.as_ref().map_or([None; 4], |w| w.phase_lags)),
        steady,
        duty_factors: DutyFactors::from_array(duty),
        duty_ratio_fore: fore,
        duty_ratio_hind: hind,
        strides_measured: window.as_ref().map_or(0, |w| w.strides),
        duration: sim.time(),
        protocol: *protocol,
        params: *params,
        stats: sim.stats(),
        footfalls: sim.take_events(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn warm_up_of(p: &Params, protocol: &Protocol) -> String {
        format!("{:?}", warm_up_from(p, 1.0, protocol, Footfalls::Measured).unwrap())
    }

    #[test]
    fn a_long_settle_has_the_warm_up_of_its_protocol_bit_for_bit() {
        let p = Params {
            controls: Controls { propulsion: 120.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let proto = Protocol::for_params(&p);
        let long = Protocol::in_strides(&p, &Strides::default().with_settle_times(10.0));
        assert_eq!(proto.warm_up_part(&p.body), long.warm_up_part(&p.body));
        assert_eq!(proto.warm_up_part(&p.body), Protocol { warmup: proto.warmup, ramp: 0.0, settle: 0.0, measure: 0.0 });
        assert_eq!(warm_up_of(&p, &proto), warm_up_of(&p, &long));
    }

    #[test]
    fn a_protocol_that_ends_within_a_tick_of_its_warm_up_is_its_own_warm_up_part() {
        let p = Params::default();
        let tick = control_period(&p.body);
        // The run ends inside the tick after the warm-up's last: that tick is cut short, its
        // midpoint falls inside the warm-up, and the warm-up runs through it.
        let short = Protocol { warmup: 10.45 * tick, ramp: 0.0, settle: 0.0, measure: 0.35 * tick };
        let long = Protocol { measure: 20.0 * tick, ..short };
        assert_eq!(short.warm_up_part(&p.body), short);
        assert_eq!(long.warm_up_part(&p.body), Protocol { warmup: long.warmup, ramp: 0.0, settle: 0.0, measure: 0.0 });
        assert_ne!(warm_up_of(&p, &short), warm_up_of(&p, &long), "the guard matters");
    }
}
