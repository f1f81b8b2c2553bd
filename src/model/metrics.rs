//! Measures of a run: Menger curvature, speed, stride frequency, duty factors and their
//! inner/outer ratios (Methods: Calculation of turning curvature; Results: Fig. 10).

use crate::model::geometry::Limb;
use crate::model::limbs::{LimbEvent, Transition};
use glam::DVec2;

/// Signed Menger curvature of three points (1/cm): 1/R of their circumcircle, positive when
/// a -> b -> c turns left (counter-clockwise). None if two points coincide.
pub fn menger_curvature(a: DVec2, b: DVec2, c: DVec2) -> Option<f64> {
    let denom = (b - a).length() * (c - b).length() * (a - c).length();
    if !(denom > 0.0) {
        return None;
    }
    Some(2.0 * (b - a).perp_dot(c - a) / denom)
}

/// Touchdowns of one limb inside [t0, t1].
pub fn touchdowns(events: &[LimbEvent], limb: Limb, t0: f64, t1: f64) -> impl Iterator<Item = &LimbEvent> {
    events.iter().filter(move |e| e.limb == limb && e.kind == Transition::Touchdown && e.t >= t0 && e.t <= t1)
}

/// Duty factor of a limb over the complete strides (touchdown to touchdown) inside [t0, t1]:
/// total stance time over total stride time. None without a complete stride.
pub fn duty_factor(events: &[LimbEvent], limb: Limb, t0: f64, t1: f64) -> Option<f64> {
    let mine: Vec<&LimbEvent> = events.iter().filter(|e| e.limb == limb && e.t >= t0 && e.t <= t1).collect();
    let (mut stance, mut stride) = (0.0, 0.0);
    let mut last_td: Option<f64> = None;
    let mut liftoff: Option<f64> = None;
    for e in mine {
        match e.kind {
            Transition::Touchdown => {
                if let (Some(td), Some(lo)) = (last_td, liftoff) {
                    stance += lo - td;
                    stride += e.t - td;
                }
                last_td = Some(e.t);
                liftoff = None;
            }
            _ => {
                if last_td.is_some() {
                    liftoff = Some(e.t);
                }
            }
        }
    }
    (stride > 0.0).then(|| stance / stride)
}

/// Mean and population standard deviation.
pub fn mean_and_spread(xs: &[f64]) -> Option<(f64, f64)> {
    if xs.is_empty() {
        return None;
    }
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    Some((mean, var.sqrt()))
}

/// What a window of a run measured from the touchdowns of a reference forelimb (LF in the
/// paper; RF for the mirror-image right turn) and the footfalls.
#[derive(Clone, Debug, PartialEq)]
pub struct WindowMetrics {
    /// Mean COM speed between the first and last reference touchdowns (cm/s).
    pub speed: f64,
    /// Menger curvature of each consecutive triple of reference touchdowns (1/cm).
    pub curvatures: Vec<f64>,
    /// Strides of the reference limb per second (Hz).
    pub stride_frequency: f64,
    /// Duty factors in limb order LF, RF, LH, RH.
    pub duty_factors: [Option<f64>; 4],
    /// Complete strides of the reference limb in the window.
    pub strides: usize,
    /// Each limb's strides and stride frequency, and whether the four are locked 1:1.
    pub gait: Gait,
    /// Each limb's touchdown after the reference limb's, as a fraction of the reference stride
    /// (limb order LF, RF, LH, RH; the reference limb's own is 0).
    pub phase_lags: [Option<f64>; 4],
}

/// The walking gait's per-limb rhythm over a window: a walk steps every limb once per stride,
/// so the four stride frequencies agree. A limb that never lifts, or steps twice while the
/// others step once (a pivot, touch-and-go steps), breaks that.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gait {
    /// Complete strides (touchdown to touchdown) of each limb in the window, LF, RF, LH, RH.
    pub strides: [usize; 4],
    /// Each limb's strides over the time between its first and last touchdown in the window
    /// (Hz); None with no complete stride.
    pub stride_frequencies: [Option<f64>; 4],
    /// Every limb completes at least `LOCK_MIN_STRIDES` strides and the four stride
    /// frequencies agree within `LOCK_TOLERANCE` (largest over smallest).
    pub locked: bool,
}

/// Fewest strides per limb for a window to show a locked gait.
pub const LOCK_MIN_STRIDES: usize = 3;
/// Largest relative disagreement of the four stride frequencies in a locked gait: 2%.
pub const LOCK_TOLERANCE: f64 = 0.02;

/// Strides and stride frequency of every limb over [t0, t1], and the lock verdict.
pub fn gait(events: &[LimbEvent], t0: f64, t1: f64) -> Gait {
    let per_limb = Limb::ALL.map(|l| {
        let tds: Vec<f64> = touchdowns(events, l, t0, t1).map(|e| e.t).collect();
        match (tds.first(), tds.last()) {
            (Some(&a), Some(&b)) if b > a => (tds.len() - 1, Some((tds.len() - 1) as f64 / (b - a))),
            _ => (0, None),
        }
    });
    let strides = per_limb.map(|x| x.0);
    let stride_frequencies = per_limb.map(|x| x.1);
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for f in stride_frequencies.iter().flatten() {
        lo = lo.min(*f);
        hi = hi.max(*f);
    }
    let locked = strides.iter().all(|&n| n >= LOCK_MIN_STRIDES) && hi <= (1.0 + LOCK_TOLERANCE) * lo;
    Gait { strides, stride_frequencies, locked }
}

/// Mean phase of each limb's touchdowns in the strides of `reference` inside [t0, t1]: for
/// every reference stride, the time from its touchdown to the limb's first touchdown in it, as
/// a fraction of the stride. None for a limb that does not land in every stride.
pub fn phase_lags(events: &[LimbEvent], reference: Limb, t0: f64, t1: f64) -> [Option<f64>; 4] {
    let refs: Vec<f64> = touchdowns(events, reference, t0, t1).map(|e| e.t).collect();
    Limb::ALL.map(|l| {
        if refs.len() < 2 {
            return None;
        }
        if l == reference {
            return Some(0.0);
        }
        let mine: Vec<f64> = touchdowns(events, l, t0, t1).map(|e| e.t).collect();
        let mut sum = 0.0;
        for w in refs.windows(2) {
            let t = mine.iter().find(|&&t| t >= w[0] && t < w[1])?;
            sum += (t - w[0]) / (w[1] - w[0]);
        }
        Some(sum / (refs.len() - 1) as f64)
    })
}

/// Measure [t0, t1] at the touchdowns of `reference`; None with fewer than two of them.
pub fn measure_window(events: &[LimbEvent], reference: Limb, t0: f64, t1: f64) -> Option<WindowMetrics> {
    let lf: Vec<&LimbEvent> = touchdowns(events, reference, t0, t1).collect();
    if lf.len() < 2 {
        return None;
    }
    let (first, last) = (lf[0], lf[lf.len() - 1]);
    let span = last.t - first.t;
    if !(span > 0.0) {
        return None;
    }
    let curvatures = lf.windows(3).filter_map(|w| menger_curvature(w[0].com, w[1].com, w[2].com)).collect();
    Some(WindowMetrics {
        speed: (last.path - first.path) / span,
        curvatures,
        stride_frequency: (lf.len() - 1) as f64 / span,
        duty_factors: Limb::ALL.map(|l| duty_factor(events, l, t0, t1)),
        strides: lf.len() - 1,
        gait: gait(events, t0, t1),
        phase_lags: phase_lags(events, reference, t0, t1),
    })
}

/// Measure the last `strides` complete strides of `reference` (a live readout); None until
/// there are that many.
pub fn recent(events: &[LimbEvent], reference: Limb, strides: usize) -> Option<WindowMetrics> {
    let tds: Vec<f64> = events.iter().filter(|e| e.limb == reference && e.kind == Transition::Touchdown).map(|e| e.t).collect();
    if strides == 0 || tds.len() < strides + 1 {
        return None;
    }
    measure_window(events, reference, tds[tds.len() - strides - 1], tds[tds.len() - 1])
}

/// A steady turn is a walking gait that repeats stride after stride: the run is stable, its
/// four limbs are locked 1:1 (`Gait::locked`), and its stride-to-stride curvature spread is at
/// most `STEADY_RELATIVE` of the curvature plus `STEADY_ABSOLUTE` (1/cm). Runs that stay up
/// but wander (docs/MODEL.md, MODEL-NOTES "Fragility"), pivots on a limb that never lifts and
/// gaits whose limbs step at different rates do not count as turns anywhere.
pub const STEADY_RELATIVE: f64 = 0.2;
pub const STEADY_ABSOLUTE: f64 = 0.005;

/// Largest |curvature| (1/cm) of straight walking that still counts as straight. The paper's
/// baseline walks straight; this model's, at low speed with a small axial shift, can settle
/// into a periodic gait that circles at up to 0.04 /cm (docs/MODEL.md, deviations).
pub const STRAIGHT_TOLERANCE: f64 = 1e-4;

/// A window of straight walking is a straight walk: gait-locked, and its mean curvature within
/// `STRAIGHT_TOLERANCE` of zero.
pub fn straight_walk(w: &WindowMetrics) -> bool {
    w.gait.locked && mean_and_spread(&w.curvatures).is_some_and(|(k, _)| k.abs() <= STRAIGHT_TOLERANCE)
}

/// What the steadiness rule reads of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steadiness {
    /// The run did not fail.
    pub stable: bool,
    /// `Gait::locked` of the measured window.
    pub gait_locked: bool,
    /// The straight walking the turn started from is a straight, locked walk
    /// ([`straight_walk`]).
    pub straight_baseline: bool,
    /// Mean curvature of the window (1/cm).
    pub curvature: Option<f64>,
    /// Stride-to-stride standard deviation of the curvature (1/cm).
    pub spread: Option<f64>,
}

/// The curvature of a steady turn (stable, gait-locked, spread within the rule); None
/// otherwise. The one rule every count of turns goes through.
pub fn steady_curvature(run: Steadiness) -> Option<f64> {
    match run {
        Steadiness { stable: true, gait_locked: true, straight_baseline: true, curvature: Some(k), spread: Some(sd) }
            if sd <= STEADY_RELATIVE * k.abs() + STEADY_ABSOLUTE =>
        {
            Some(k)
        }
        _ => None,
    }
}

/// Why a stable run is not a steady turn by [`steady_curvature`], in words (empty when it is
/// one, or when it fell: a fall is its own verdict).
pub fn unsteady_reasons(run: Steadiness) -> Vec<String> {
    let mut why = Vec::new();
    if !run.stable {
        return why;
    }
    if !run.gait_locked {
        why.push("its limbs do not step 1:1 (the gait is not locked)".to_string());
    }
    if !run.straight_baseline {
        why.push(format!("the straight walk at this propulsion and axial shift is not straight and locked (|curvature| above {STRAIGHT_TOLERANCE} 1/cm)"));
    }
    match (run.curvature, run.spread) {
        (Some(k), Some(sd)) if sd > STEADY_RELATIVE * k.abs() + STEADY_ABSOLUTE => why.push(format!(
            "its curvature wanders from stride to stride (spread {sd:.4} 1/cm, above {STEADY_RELATIVE} x |curvature| + {STEADY_ABSOLUTE} = {:.4})",
            STEADY_RELATIVE * k.abs() + STEADY_ABSOLUTE
        )),
        (Some(_), Some(_)) => {}
        _ => why.push("too few strides were measured".to_string()),
    }
    why
}

/// Inner over outer duty factor for fore- and hindlimbs. The inner side is the side of the
/// turn (left for curvature >= 0).
pub fn duty_ratios(duty: &[Option<f64>; 4], curvature: f64) -> (Option<f64>, Option<f64>) {
    let ratio = |inner: Limb| {
        let (i, o) = (duty[inner.index()]?, duty[inner.mirror().index()]?);
        (o > 0.0).then(|| i / o)
    };
    if curvature >= 0.0 {
        (ratio(Limb::LF), ratio(Limb::LH))
    } else {
        (ratio(Limb::RF), ratio(Limb::RH))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn on_circle(r: f64, angle: f64) -> DVec2 {
        DVec2::new(r * libm::cos(angle), r * libm::sin(angle))
    }

    #[test]
    fn menger_curvature_of_points_on_a_circle() {
        for r in [0.5, 3.0, 40.0] {
            let (a, b, c) = (on_circle(r, 0.1), on_circle(r, 0.5), on_circle(r, 1.3));
            // Counter-clockwise: a left turn, positive curvature 1/R.
            assert!((menger_curvature(a, b, c).unwrap() - 1.0 / r).abs() < 1e-12 / r);
            assert!((menger_curvature(c, b, a).unwrap() + 1.0 / r).abs() < 1e-12 / r);
        }
        let straight = menger_curvature(DVec2::ZERO, DVec2::X, DVec2::X * 2.0).unwrap();
        assert_eq!(straight, 0.0);
        assert_eq!(menger_curvature(DVec2::ZERO, DVec2::ZERO, DVec2::X), None);
    }

    fn ev(limb: Limb, kind: Transition, t: f64) -> LimbEvent {
        LimbEvent { limb, kind, t, paw: DVec2::ZERO, com: DVec2::new(t, 0.0), path: t * 10.0 }
    }

    #[test]
    fn duty_factor_counts_complete_strides_only() {
        let e = [
            ev(Limb::LF, Transition::LiftoffExtended, 0.5),
            ev(Limb::LF, Transition::Touchdown, 1.0),
            ev(Limb::LF, Transition::LiftoffUnloaded, 1.75),
            ev(Limb::LF, Transition::Touchdown, 2.0),
            ev(Limb::LF, Transition::LiftoffExtended, 2.5),
            ev(Limb::LF, Transition::Touchdown, 3.0),
            ev(Limb::LF, Transition::LiftoffExtended, 3.9),
        ];
        let df = duty_factor(&e, Limb::LF, 0.0, 10.0).unwrap();
        assert!((df - (0.75 + 0.5) / 2.0).abs() < 1e-12);
        assert_eq!(duty_factor(&e, Limb::RF, 0.0, 10.0), None);
        let m = measure_window(&e, Limb::LF, 0.0, 10.0).unwrap();
        assert_eq!(recent(&e, Limb::LF, 2), Some(m.clone()));
        assert_eq!(recent(&e, Limb::LF, 1).unwrap().strides, 1);
        assert_eq!(recent(&e, Limb::LF, 3), None);
        assert!(measure_window(&e, Limb::RF, 0.0, 10.0).is_none());
        assert_eq!(m.strides, 2);
        assert!((m.speed - 10.0).abs() < 1e-12 && (m.stride_frequency - 1.0).abs() < 1e-12);
        assert_eq!(m.curvatures, vec![0.0]);
    }

    #[test]
    fn ratios_are_inner_over_outer() {
        let duty = [Some(0.8), Some(0.6), Some(0.5), Some(0.7)];
        let (f, h) = duty_ratios(&duty, 0.1);
        assert!((f.unwrap() - 0.8 / 0.6).abs() < 1e-12 && (h.unwrap() - 0.5 / 0.7).abs() < 1e-12);
        let (f, h) = duty_ratios(&duty, -0.1);
        assert!((f.unwrap() - 0.6 / 0.8).abs() < 1e-12 && (h.unwrap() - 0.7 / 0.5).abs() < 1e-12);
    }

    #[test]
    fn a_run_that_is_not_steady_says_why() {
        let run = Steadiness { stable: true, gait_locked: true, straight_baseline: true, curvature: Some(0.1), spread: Some(0.02) };
        assert!(unsteady_reasons(run).is_empty());
        let why = unsteady_reasons(Steadiness { gait_locked: false, straight_baseline: false, spread: Some(0.03), ..run });
        assert_eq!(why.len(), 3, "{why:?}");
        assert!(why[0].contains("1:1") && why[1].contains("straight walk") && why[2].contains("spread 0.0300"), "{why:?}");
        assert!(unsteady_reasons(Steadiness { stable: false, ..run }).is_empty());
        assert_eq!(unsteady_reasons(Steadiness { curvature: None, spread: None, ..run }), vec!["too few strides were measured".to_string()]);
    }

    #[test]
    fn a_steady_turn_is_stable_gait_locked_and_within_the_spread_rule_for_either_sign() {
        let run = |k: f64, sd: f64, gait_locked: bool| Steadiness { stable: true, gait_locked, straight_baseline: true, curvature: Some(k), spread: Some(sd) };
        // The allowance is 0.2 |k| + 0.005: 0.025 at |k| = 0.1, for either sign.
        assert_eq!(steady_curvature(run(-0.1, 0.02, true)), Some(-0.1));
        assert_eq!(steady_curvature(run(0.1, 0.02, true)), Some(0.1));
        assert_eq!(steady_curvature(run(-0.1, 0.03, true)), None);
        // Periodic, but not a 1:1 walk: never a turn.
        assert_eq!(steady_curvature(run(0.1, 0.0, false)), None);
        assert_eq!(steady_curvature(Steadiness { stable: false, ..run(0.1, 0.0, true) }), None);
        // Measured from a baseline that circles by itself: not a turn of the asymmetry.
        assert_eq!(steady_curvature(Steadiness { straight_baseline: false, ..run(0.1, 0.0, true) }), None);
    }

    /// Touchdowns of each limb at these times.
    fn footfalls(times: [&[f64]; 4]) -> Vec<LimbEvent> {
        let mut e: Vec<LimbEvent> = Limb::ALL.iter().flat_map(|&l| times[l.index()].iter().map(move |&t| ev(l, Transition::Touchdown, t))).collect();
        e.sort_by(|a, b| a.t.total_cmp(&b.t));
        e
    }

    #[test]
    fn a_gait_is_locked_when_every_limb_strides_at_one_rate() {
        let lf: Vec<f64> = (0..5).map(|k| k as f64).collect();
        let shifted = |d: f64| lf.iter().map(|t| t + d).collect::<Vec<f64>>();
        let (rf, lh, rh) = (shifted(0.5), shifted(0.25), shifted(0.75));
        let g = gait(&footfalls([&lf, &rf, &lh, &rh]), 0.0, 10.0);
        assert!(g.locked && g.strides == [4; 4], "{g:?}");
        assert!(g.stride_frequencies.iter().all(|f| (f.unwrap() - 1.0).abs() < 1e-12));
        let lags = phase_lags(&footfalls([&lf, &rf, &lh, &rh]), Limb::LF, 0.0, 10.0);
        assert_eq!(lags, [Some(0.0), Some(0.5), Some(0.25), Some(0.75)]);
        // LH steps twice per stride: 2 Hz against 1 Hz.
        let twice: Vec<f64> = (0..9).map(|k| 0.25 + 0.5 * k as f64).collect();
        let g = gait(&footfalls([&lf, &rf, &twice, &rh]), 0.0, 10.0);
        assert!(!g.locked && g.strides[Limb::LH.index()] == 8, "{g:?}");
        // RH never lifts: no stride at all.
        let g = gait(&footfalls([&lf, &rf, &lh, &[]]), 0.0, 10.0);
        assert!(!g.locked && g.stride_frequencies[Limb::RH.index()].is_none(), "{g:?}");
        // Two strides each are too few to call a lock.
        let short = |v: &[f64]| v[..3].to_vec();
        let g = gait(&footfalls([&short(&lf), &short(&rf), &short(&lh), &short(&rh)]), 0.0, 10.0);
        assert!(!g.locked && g.strides == [2; 4], "{g:?}");
        // Within 2%: 1 Hz and 1.015 Hz lock, 1 Hz and 1.03 Hz do not.
        for (rate, locked) in [(1.015, true), (1.03, false)] {
            let other: Vec<f64> = (0..5).map(|k| 0.5 + k as f64 / rate).collect();
            assert_eq!(gait(&footfalls([&lf, &other, &lh, &rh]), 0.0, 10.0).locked, locked, "{rate}");
        }
    }
}
