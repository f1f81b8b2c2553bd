//! Controls for a person watching (the page) and for the pilot: the protocol's start, shorter,
//! then every change of the target slewed at a bounded rate; and the live readout's judgement of
//! the gait by the figures' own steady-turn rule (docs/MODEL.md point 12).

use crate::model::geometry::Limb;
use crate::model::limbs::{LimbEvent, Transition};
use crate::model::metrics::{mean_and_spread, measure_window, steady_curvature, straight_walk, Steadiness};
use crate::model::params::{Controls, Group, Params, TABLE};
use crate::model::protocol::{self, estimated_stride_period, Protocol};
use serde::Serialize;

/// Controls for an interactive run. The start follows the protocol: straight walking through
/// the warm-up, then the turning asymmetry ramped in. Every change of the target is slewed,
/// during the start too: each control moves toward it at most its whole range per
/// `SLEW_TIME`, so a slider dragged end to end does not hit the model as a step.
#[derive(Clone, Copy, Debug)]
pub struct Steering {
    target: Controls,
    /// The controls slewed toward the target; applied as they are after the start, with the
    /// start's asymmetry gain during it.
    base: Controls,
    applied: Controls,
    start: Protocol,
    /// Seconds for each control (in TABLE order) to cross its whole range.
    slew_time: [f64; 5],
    /// Time (s) at which the applied controls last changed.
    changed_at: f64,
}

/// Time (s) for a control to cross its whole range after the start.
pub const SLEW_TIME: f64 = 4.0;

impl Steering {
    /// Steering toward `params.controls`, from a start at time 0: a shorter start than the
    /// measuring protocol's (3 strides straight, 3 strides of ramp), for a person watching.
    pub fn new(params: &Params) -> Steering {
        let stride = estimated_stride_period(params);
        Steering::with_start(params, Protocol { warmup: 3.0 * stride, ramp: 3.0 * stride, settle: 0.0, measure: 0.0 })
    }

    /// Steering that starts as the measuring protocol does (`Protocol::for_params`: 8 strides
    /// straight, 6 strides of ramp), for a start run off-screen before anyone watches.
    pub fn protocol_start(params: &Params) -> Steering {
        let p = Protocol::for_params(params);
        Steering::with_start(params, Protocol { settle: 0.0, measure: 0.0, ..p })
    }

    fn with_start(params: &Params, start: Protocol) -> Steering {
        Steering {
            target: params.controls,
            base: params.controls,
            applied: params.controls.with_asymmetry_gain(0.0),
            start,
            slew_time: [SLEW_TIME; 5],
            changed_at: 0.0,
        }
    }

    /// Let the controls cross their range in these times (s, > 0; in the order propulsion,
    /// bending, lateral force, lateral shift, axial shift).
    pub fn set_slew_times(&mut self, slew_time: [f64; 5]) {
        self.slew_time = slew_time.map(|t| t.max(1e-3));
    }

    /// Take these controls as both the target and the applied value from time `t` on (a
    /// schedule sets them).
    pub fn hold(&mut self, controls: Controls, t: f64) {
        if controls != self.applied {
            self.changed_at = t;
        }
        self.target = controls;
        self.base = controls;
        self.applied = controls;
    }

    pub fn target(&self) -> &Controls {
        &self.target
    }
    pub fn applied(&self) -> &Controls {
        &self.applied
    }
    /// Seconds from the start until the asymmetry is fully in (warm-up plus ramp).
    pub fn start_end(&self) -> f64 {
        self.start.warmup + self.start.ramp
    }

    /// Time (s) at which the applied controls last changed: the end of the start at the
    /// earliest, later while a control moves to a new target.
    pub fn changed_at(&self) -> f64 {
        self.changed_at
    }

    /// Where the start is at time t: "warm-up", "ramp", or "steering" once it is over.
    pub fn stage(&self, t: f64) -> &'static str {
        if t < self.start.warmup {
            "warm-up"
        } else if t < self.start_end() {
            "ramp"
        } else {
            "steering"
        }
    }

    /// A new target (already validated).
    pub fn set_target(&mut self, target: Controls) {
        self.target = target;
    }

    /// The controls to apply at time `t`, `dt` seconds after the previous call.
    pub fn update(&mut self, t: f64, dt: f64) -> Controls {
        let before = self.applied;
        if self.base != self.target {
            let mut p = Params { controls: self.base, ..Params::default() };
            let goal = Params { controls: self.target, ..Params::default() };
            for (s, slew) in TABLE.iter().filter(|s| s.group == Group::Controls).zip(self.slew_time) {
                let (now, goal) = (p.get(s.id), goal.get(s.id));
                let max_step = (s.max - s.min) * dt / slew;
                p.set(s.id, now + (goal - now).clamp(-max_step, max_step));
            }
            self.base = p.controls;
        }
        // The start: the asymmetry on the protocol's ramp (a change of the target during it
        // slewed as after it: one near the ramp's end once stepped the lateral shift by 0.37 cm
        // at 850 dyn, and the model fell).
        self.applied = if t < self.start_end() { self.base.with_asymmetry_gain(self.start.gain(t)) } else { self.base };
        if self.applied != before {
            self.changed_at = t + dt;
        }
        self.applied
    }
}

// ---------------------------------------------------------------- the live readout's judgement

/// Reference strides the live readout lets pass after the controls stop moving before it
/// measures: the protocol's settling phase.
pub const SETTLE_STRIDES: usize = 4;
/// Reference strides the live readout measures: the protocol's measured window.
pub const MEASURE_STRIDES: usize = 8;
/// Reference strides more it waits for a gait to become steady before it calls it not steady:
/// after a quick change of a slider (slewed in well under the protocol's 6-stride ramp) the
/// transient can outlast the protocol's settling. A steady window is a turn as soon as it is.
pub const PATIENCE_STRIDES: usize = 12;
/// Estimated strides without a touchdown of the reference forelimb after which its paw counts
/// as stopped.
pub const STALL_STRIDES: f64 = 8.0;

/// What the live readout says of the gait.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The start-up: straight walking, then the turn ramped in.
    Starting,
    /// The controls moved (or the body was pushed) too few strides ago to judge the gait.
    Settling,
    /// A steady gait with straight controls: the straight walk of the figures' baseline rule.
    Straight,
    /// A steady turn by the figures' rule (`metrics::steady_curvature`).
    Turning,
    /// Judged and not a steady turn, for as long as the readout waits for one.
    NotSteady,
    /// The model fell.
    Fallen,
}

/// Why a gait is not steady, for the plain words.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unsteady {
    /// Not every limb steps once per stride (`Gait::locked`).
    NotLocked,
    /// Locked, but the curvature changes from stride to stride beyond the spread rule.
    Wandering,
    /// Repeating, but the straight walk at this propulsion and axial shift circles by itself,
    /// so the curvature is not the steering's (rule 4 of docs/MODEL.md point 13).
    Circling,
    /// Not steady, on a circle smaller than a quarter of the body length: turning on the spot.
    Spinning,
    /// The reference forelimb stopped stepping.
    Stalled,
}

/// The live run the readout judges.
#[derive(Clone, Copy, Debug)]
pub struct LiveRun<'a> {
    /// The run's footfalls (the oldest may have been dropped).
    pub events: &'a [LimbEvent],
    /// The reference forelimb: LF, RF for a right turn (as the protocol measures).
    pub reference: Limb,
    /// Time (s) from which the gait is the current controls' (`Steering::changed_at`, or a
    /// push's time when later).
    pub since: f64,
    /// Time now (s).
    pub now: f64,
    /// The start-up is under way.
    pub starting: bool,
    /// The model has fallen.
    pub fallen: bool,
    /// The applied controls are straight (no turning asymmetry).
    pub straight: bool,
    /// Body length L (cm), for `Unsteady::Spinning`.
    pub body_length: f64,
    /// The stride period expected at these controls (s, `estimated_stride_period`).
    pub stride_period: f64,
}

/// What the readout can say: the verdict, the curvature of a steady gait, and how far it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judgement {
    pub verdict: Verdict,
    /// Why not steady (with `Verdict::NotSteady`).
    pub why: Option<Unsteady>,
    /// Mean curvature of the measured window (1/cm), with `Straight` and `Turning` only.
    pub curvature: Option<f64>,
    /// Stride-to-stride spread of the measured window's curvature (1/cm), once measured.
    pub spread: Option<f64>,
    /// Complete reference strides since `since` (counted up to `needed`), and how many a
    /// verdict needs.
    pub strides: usize,
    pub needed: usize,
}

/// Judge the last strides of a live run by the figures' rule: after `SETTLE_STRIDES` reference
/// strides of settling, the last `MEASURE_STRIDES` go through `metrics::steady_curvature` with
/// the run's own stability and lock. `baseline()` says whether the straight walk at these
/// propulsion and axial shift is a straight, locked walk (rule 4; asked only when the rest of
/// the rule holds, for a turn); a straight gait is its own baseline, as in the protocol.
pub fn judge(run: &LiveRun, baseline: impl FnOnce() -> bool) -> Judgement {
    let needed = SETTLE_STRIDES + MEASURE_STRIDES;
    let blank = Judgement { verdict: Verdict::Settling, why: None, curvature: None, spread: None, strides: 0, needed };
    if run.fallen {
        return Judgement { verdict: Verdict::Fallen, ..blank };
    }
    if run.starting {
        return Judgement { verdict: Verdict::Starting, ..blank };
    }
    let tds: Vec<f64> = run.events.iter().filter(|e| e.limb == run.reference && e.kind == Transition::Touchdown && e.t >= run.since).map(|e| e.t).collect();
    let strides = tds.len().saturating_sub(1);
    let last = tds.last().copied().unwrap_or(run.since);
    if run.now - last > STALL_STRIDES * run.stride_period && run.now - run.since > STALL_STRIDES * run.stride_period {
        return Judgement { verdict: Verdict::NotSteady, why: Some(Unsteady::Stalled), strides: strides.min(needed), ..blank };
    }
    let Some(w) = (strides >= needed).then(|| measure_window(run.events, run.reference, tds[strides - MEASURE_STRIDES], tds[strides])).flatten() else {
        return Judgement { strides, ..blank };
    };
    let (k, sd) = mean_and_spread(&w.curvatures).map_or((None, None), |(k, sd)| (Some(k), Some(sd)));
    let rule = |straight_baseline| steady_curvature(Steadiness { stable: true, gait_locked: w.gait.locked, straight_baseline, curvature: k, spread: sd });
    let measured = Judgement { spread: sd, strides: needed, ..blank };
    // The rest of the rule first: the baseline costs a run of the protocol.
    if rule(true).is_some() {
        let straight_baseline = if run.straight { straight_walk(&w) } else { baseline() };
        if let Some(k) = rule(straight_baseline) {
            let verdict = if run.straight { Verdict::Straight } else { Verdict::Turning };
            return Judgement { verdict, curvature: Some(k), ..measured };
        }
    }
    if strides < needed + PATIENCE_STRIDES {
        return measured;
    }
    let why = if k.is_some_and(|k| k.abs() * run.body_length > 4.0) {
        Unsteady::Spinning
    } else if !w.gait.locked {
        Unsteady::NotLocked
    } else if rule(true).is_none() {
        Unsteady::Wandering
    } else {
        Unsteady::Circling
    };
    Judgement { verdict: Verdict::NotSteady, why: Some(why), ..measured }
}

/// Rule 4 of the steady turn for the live readout: the straight walk at these parameters'
/// propulsion and axial shift, run through the measuring protocol as the figures' baseline is,
/// is stable, gait-locked and straight (`Outcome::straight_baseline`). The same for a turn to
/// either side: the start of a right turn is the mirror image of a left turn's, and the
/// verdict of its baseline is the same (tested).
pub fn straight_baseline(params: &Params) -> bool {
    let p = Params { controls: params.controls.with_asymmetry_gain(0.0), ..*params };
    protocol::run(&p, &Protocol::for_params(&p)).is_ok_and(|o| o.straight_baseline)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steering_starts_like_the_protocol_then_slews() {
        let mut p = Params::default();
        p.controls.bending = 0.5;
        p.controls.axial_shift = 1.0;
        let mut s = Steering::new(&p);
        assert_eq!(s.update(0.0, 0.0).bending, 0.0);
        assert_eq!(s.update(0.0, 0.0).axial_shift, 1.0);
        let end = s.start_end();
        assert!((s.update(end - 0.5 * s.start.ramp, 0.01).bending - 0.25).abs() < 1e-12);
        let mut t = 0.0;
        while t < end + 0.1 {
            t += 0.01;
            s.update(t, 0.01);
        }
        assert_eq!(s.applied().bending, 0.5);
        // The controls stopped moving at the end of the ramp.
        assert!((s.changed_at() - end).abs() <= 0.025, "{} against {end}", s.changed_at());
        // A jump of the target moves the applied value by at most range * dt / SLEW_TIME.
        s.set_target(Controls { bending: -2.0, ..p.controls });
        let mut last = s.update(t, 0.01).bending;
        assert!((last - (0.5 - 4.0 * 0.01 / SLEW_TIME)).abs() < 1e-12);
        for _ in 0..1000 {
            t += 0.01;
            let b = s.update(t, 0.01).bending;
            assert!(b <= last && b >= -2.0);
            last = b;
        }
        assert_eq!(last, -2.0);
        // It got there 2.5 / (4 / SLEW_TIME) = 2.5 s after the jump, and has not moved since.
        assert!((s.changed_at() - (end + 0.1 + 2.5)).abs() < 0.03, "{}", s.changed_at());
    }

    #[test]
    fn a_change_of_the_target_during_the_start_is_slewed_too() {
        let p = Params {
            controls: Controls { propulsion: 850.0, lateral_force: 50.0, axial_shift: 0.6, ..Controls::default() },
            ..Params::default()
        };
        let mut s = Steering::new(&p);
        let (end, dt) = (s.start_end(), 0.01);
        let mut t = 0.0;
        while t < 0.9 * end {
            s.update(t, dt);
            t += dt;
        }
        s.set_target(Controls { lateral_shift: 0.4, ..p.controls });
        let range = TABLE.iter().find(|r| r.name == "lateral-shift").map(|r| r.max - r.min).unwrap();
        let mut last = s.applied().lateral_shift;
        while t < end + 2.0 {
            let now = s.update(t, dt).lateral_shift;
            // The slew's step, and the ramp's own growth of what has been slewed in so far.
            let ramp = 0.4 * (s.start.gain(t) - s.start.gain(t - dt));
            assert!(now - last <= range * dt / SLEW_TIME + ramp + 1e-12, "a step of {} at t = {t}", now - last);
            last = now;
            t += dt;
        }
        assert_eq!(last, 0.4);
    }

    #[test]
    fn the_protocol_start_is_the_measuring_protocols() {
        let p = Params {
            controls: Controls { propulsion: 100.0, bending: 0.5, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let (s, proto) = (Steering::protocol_start(&p), Protocol::for_params(&p));
        assert_eq!((s.start.warmup, s.start.ramp), (proto.warmup, proto.ramp));
        // The live readout settles and measures as many strides as the protocol.
        let stride = estimated_stride_period(&p);
        assert!((proto.settle / stride - SETTLE_STRIDES as f64).abs() < 1e-9);
        assert!((proto.measure / stride - MEASURE_STRIDES as f64).abs() < 1e-9);
    }

    #[test]
    fn each_control_slews_at_its_own_rate() {
        let p = Params {
            controls: Controls { propulsion: 300.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let mut s = Steering::new(&p);
        s.set_slew_times([2.0, 1.0, 2.0, 4.0, 4.0]);
        let t = s.start_end() + 1.0;
        s.hold(p.controls, t);
        s.set_target(Controls { propulsion: 1000.0, bending: 1.0, lateral_force: 200.0, lateral_shift: 0.5, axial_shift: 0.0 });
        let c = s.update(t, 0.01);
        let range = |name: &str| TABLE.iter().find(|r| r.name == name).map(|r| r.max - r.min).unwrap();
        assert!((c.propulsion - (300.0 + range("propulsion") * 0.01 / 2.0)).abs() < 1e-9);
        assert!((c.bending - range("bending") * 0.01 / 1.0).abs() < 1e-12);
        assert!((c.lateral_force - range("lateral-force") * 0.01 / 2.0).abs() < 1e-9);
        assert!((c.lateral_shift - range("lateral-shift") * 0.01 / 4.0).abs() < 1e-12);
        assert!((c.axial_shift - (1.0 - range("axial-shift") * 0.01 / 4.0)).abs() < 1e-12);
    }

    /// A simulation of a live run and what its readout needs.
    struct Live {
        sim: crate::model::dynamics::Simulation,
        steering: Steering,
        params: Params,
    }

    impl Live {
        fn as_run(&self) -> LiveRun<'_> {
            let c = self.params.controls;
            LiveRun {
                events: self.sim.events(),
                reference: if c.turn_sign() < 0.0 { Limb::RF } else { Limb::LF },
                since: self.steering.changed_at(),
                now: self.sim.time(),
                starting: self.sim.time() < self.steering.start_end(),
                fallen: self.sim.failure().is_some(),
                straight: c.is_straight(),
                body_length: self.params.body.length,
                stride_period: estimated_stride_period(&self.params),
            }
        }
    }

    /// A live run of these controls from the protocol's start (or the page's shorter one),
    /// `extra` seconds past it.
    fn live_run(c: Controls, extra: f64, page_start: bool) -> (Live, f64) {
        use crate::model::dynamics::Simulation;
        use crate::model::protocol::CONTROL_PERIOD;
        let params = Params { controls: c, ..Params::default() };
        let mut sim = Simulation::with_start(&Params { controls: c.with_asymmetry_gain(0.0), ..params }, c.turn_sign()).unwrap();
        let mut steering = if page_start { Steering::new(&params) } else { Steering::protocol_start(&params) };
        let end = steering.start_end() + extra;
        while sim.time() < end && sim.failure().is_none() {
            sim.set_controls(steering.update(sim.time(), CONTROL_PERIOD)).unwrap();
            sim.advance(CONTROL_PERIOD);
        }
        (Live { sim, steering, params }, estimated_stride_period(&params))
    }

    /// That run, judged.
    fn judged_from(c: Controls, extra: f64, page_start: bool) -> (Judgement, f64) {
        let (live, stride) = live_run(c, extra, page_start);
        (judge(&live.as_run(), || straight_baseline(&live.params)), stride)
    }

    fn judged(c: Controls, extra: f64) -> (Judgement, f64) {
        judged_from(c, extra, false)
    }

    fn c(propulsion: f64, bending: f64, lateral_force: f64, axial_shift: f64) -> Controls {
        Controls { propulsion, bending, lateral_force, lateral_shift: 0.0, axial_shift }
    }

    #[test]
    fn the_live_readout_calls_the_figures_steady_turns_steady_and_agrees_with_their_curvature() {
        use crate::model::protocol::run;
        // Table 1's mouse: 0.5 rad of bending at 100 dyn (the slow preset), to either side, and
        // the straight walk.
        for controls in [c(100.0, 0.5, 0.0, 1.0), c(100.0, -0.5, 0.0, 1.0), c(330.0, 0.0, 200.0, 1.0)] {
            let (j, stride) = judged(controls, 20.0 * estimated_stride_period(&Params { controls, ..Params::default() }));
            let p = Params { controls, ..Params::default() };
            let o = run(&p, &Protocol::for_params(&p)).unwrap();
            assert_eq!(j.verdict, Verdict::Turning, "{controls:?}: {j:?}");
            let (live, figure) = (j.curvature.unwrap(), o.steady_curvature().unwrap());
            assert!((live - figure).abs() < 0.01 * figure.abs(), "{controls:?}: {live} live, {figure} in the figures (stride {stride} s)");
        }
        let (j, _) = judged(c(330.0, 0.0, 0.0, 1.0), 6.0);
        assert_eq!((j.verdict, j.why), (Verdict::Straight, None), "{j:?}");
        assert!(j.curvature.unwrap().abs() <= crate::model::metrics::STRAIGHT_TOLERANCE);
    }

    #[test]
    fn the_live_readout_settles_before_it_judges() {
        // Just after the start: a few strides since the controls stopped moving.
        let (j, _) = judged(c(100.0, 0.5, 0.0, 1.0), 2.0);
        assert_eq!(j.verdict, Verdict::Settling, "{j:?}");
        assert!(j.strides < j.needed && j.curvature.is_none() && j.needed == SETTLE_STRIDES + MEASURE_STRIDES);
        let (j, _) = judged(c(100.0, 0.5, 0.0, 1.0), -1.0);
        assert_eq!(j.verdict, Verdict::Starting);
    }

    #[test]
    fn a_spin_on_the_spot_is_no_turn() {
        // 500 dyn of lateral force at 100 dyn from the page's start: the forelimbs step at twice
        // the hindlimbs' rate around a point about 1 cm away (once read as a 1.2 /cm turn).
        let (j, _) = judged_from(c(100.0, 0.0, 500.0, 1.0), 40.0, true);
        assert_eq!((j.verdict, j.why, j.curvature), (Verdict::NotSteady, Some(Unsteady::Spinning), None), "{j:?}");
    }

    #[test]
    fn a_fall_is_judged_fallen() {
        // 1.5 rad of bending at 330 dyn falls (the protocol: support lost during settling).
        let (j, _) = judged(c(330.0, 1.5, 0.0, 1.0), 30.0);
        assert_eq!((j.verdict, j.curvature), (Verdict::Fallen, None), "{j:?}");
    }

    #[test]
    fn a_straight_baseline_is_the_figures_and_the_same_for_either_side() {
        use crate::model::protocol::run;
        // Straight; straight; straight; a straight walk that circles at 0.03 /cm; one that falls.
        for (propulsion, axial_shift, straight) in [(100.0, 1.0, true), (330.0, 0.0, true), (850.0, 0.4, true), (34.0, 0.4, false), (100.0, 0.0, false)] {
            let turn = |bending| {
                let p = Params { controls: Controls { propulsion, bending, axial_shift, ..Controls::default() }, ..Params::default() };
                (run(&p, &Protocol::for_params(&p)).unwrap().straight_baseline, straight_baseline(&p))
            };
            let ((left, live_left), (right, live_right)) = (turn(0.1), turn(-0.1));
            assert_eq!((live_left, live_right), (left, right), "{propulsion} dyn, {axial_shift} cm");
            assert_eq!((left, right), (straight, straight), "{propulsion} dyn, {axial_shift} cm");
        }
    }

    #[test]
    fn a_walk_that_circles_by_itself_is_not_steady_and_nor_is_a_turn_from_it() {
        // At 34 dyn and 0.4 cm of axial shift the straight walk settles into a circle.
        let straight = c(34.0, 0.0, 0.0, 0.4);
        let (j, _) = judged(straight, 60.0 * estimated_stride_period(&Params { controls: straight, ..Params::default() }));
        assert_eq!((j.verdict, j.why, j.curvature), (Verdict::NotSteady, Some(Unsteady::Circling), None), "{j:?}");
        // A turn that repeats, from a baseline that circles (there, turns do not lock): no turn.
        let (run, _) = live_run(c(100.0, 0.5, 0.0, 1.0), 50.0, false);
        let j = judge(&run.as_run(), || false);
        assert_eq!((j.verdict, j.why, j.curvature), (Verdict::NotSteady, Some(Unsteady::Circling), None), "{j:?}");
        assert_eq!(judge(&run.as_run(), || true).verdict, Verdict::Turning);
    }

    #[test]
    fn without_reference_touchdowns_the_gait_is_stalled() {
        let run = LiveRun {
            events: &[],
            reference: Limb::LF,
            since: 10.0,
            now: 30.0,
            starting: false,
            fallen: false,
            straight: true,
            body_length: 10.0,
            stride_period: 0.5,
        };
        let j = judge(&run, || true);
        assert_eq!((j.verdict, j.why), (Verdict::NotSteady, Some(Unsteady::Stalled)));
        let j = judge(&LiveRun { now: 13.0, ..run }, || true);
        assert_eq!(j.verdict, Verdict::Settling);
    }
}
