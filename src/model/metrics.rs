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

/// A steady turn repeats stride after stride: its stride-to-stride curvature spread is at most
/// `STEADY_RELATIVE` of the curvature plus `STEADY_ABSOLUTE` (1/cm). Runs that stay up but
/// wander (docs/MODEL.md, MODEL-NOTES "Fragility") do not count toward a largest curvature.
pub const STEADY_RELATIVE: f64 = 0.2;
pub const STEADY_ABSOLUTE: f64 = 0.005;

/// The curvature of a stable run whose spread passes the steadiness rule; None otherwise.
pub fn steady_curvature(stable: bool, curvature: Option<f64>, spread: Option<f64>) -> Option<f64> {
    match (stable, curvature, spread) {
        (true, Some(k), Some(sd)) if sd <= STEADY_RELATIVE * k.abs() + STEADY_ABSOLUTE => Some(k),
        _ => None,
    }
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
}
