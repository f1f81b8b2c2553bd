//! Straight walking: stable, straight, left-right symmetric, faster with more propulsion.

mod common;
// The same tests under Node: `wasm-pack test --node` (tests/wasm.rs has the wasm-only ones).
use common::*;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn assert_straight_and_symmetric(f0: f64, a: f64) -> f64 {
    let o = outcome(controls(f0, 0.0, 0.0, 0.0, a));
    assert!(o.stable, "F0 {f0} a {a}: {:?}", o.failure);
    let k = o.curvature.unwrap();
    // docs/MODEL.md: straight to 1e-4 /cm, every limb striding at one rate.
    assert!(k.abs() < 1e-4, "F0 {f0} a {a}: curvature {k}");
    assert!(o.gait_locked && o.straight_baseline, "F0 {f0} a {a}: strides {:?}", o.strides);
    let d = o.duty_factors;
    let (lf, rf, lh, rh) = (d.LF.unwrap(), d.RF.unwrap(), d.LH.unwrap(), d.RH.unwrap());
    assert!((lf - rf).abs() < 1e-3 && (lh - rh).abs() < 1e-3, "F0 {f0} a {a}: duty {d:?}");
    assert!(o.strides_measured >= 6, "F0 {f0}: {} strides", o.strides_measured);
    o.speed.unwrap()
}

fn assert_speed_rises(a: f64, propulsions: &[f64]) -> Vec<f64> {
    let mut speeds: Vec<f64> = vec![];
    for &f0 in propulsions {
        let v = assert_straight_and_symmetric(f0, a);
        assert!(speeds.last().is_none_or(|&u| v > u), "speed must rise with propulsion: {speeds:?} then {v}");
        speeds.push(v);
    }
    speeds
}

#[test]
fn with_axial_shift_walking_is_stable_and_straight_from_1_to_40_cm_per_s() {
    let speeds = assert_speed_rises(1.0, &[35.0, 70.0, 150.0, 330.0, 700.0, 1000.0, 1400.0]);
    assert!(speeds[0] <= 1.1 && speeds[speeds.len() - 1] >= 40.0, "{speeds:?}");
    // With 0.4 cm the same from about 1.2 cm/s: below that, docs/MODEL.md reports a
    // symmetry-broken gait that walks in circles.
    assert_speed_rises(0.4, &[60.0, 150.0, 330.0, 700.0, 1400.0]);
}

#[test]
fn slow_walking_with_a_small_axial_shift_breaks_symmetry_and_is_flagged() {
    // Recorded in docs/MODEL.md: stable, periodic, locked 1:1, and turning with no asymmetry at
    // all; it is not a straight baseline, so no turn measured from it counts.
    let o = outcome(controls(35.0, 0.0, 0.0, 0.0, 0.4));
    assert!(o.stable && o.gait_locked);
    assert!(o.curvature.unwrap().abs() > 0.01 && o.curvature_spread.unwrap() < 1e-3, "{:?}", o.curvature);
    assert!(!o.straight_baseline && !o.steady);
    // Slower still, two limbs step twice per stride of the other two: not a locked walk.
    let o = outcome(controls(30.0, 0.0, 0.0, 0.0, 0.4));
    assert!(o.stable && !o.gait_locked && !o.straight_baseline, "{:?}", o.strides);
    let s = o.strides;
    assert!(s.RF.max(s.LH) as f64 > 1.2 * s.LF.min(s.RH) as f64, "{s:?}");
    // A bending turn at that propulsion and axial shift does not count, whatever it measures.
    let turn = outcome(controls(30.0, 0.3, 0.0, 0.0, 0.4));
    assert!(!turn.straight_baseline && turn.steady_curvature().is_none(), "{:?}", turn.curvature);
}

#[test]
fn with_a_one_cm_axial_shift_every_limb_strides_once_per_stride_from_10_to_1666_dyn() {
    for f0 in [10.0, 30.0, 100.0, 330.0, 1000.0, 1666.0] {
        let o = outcome(controls(f0, 0.0, 0.0, 0.0, 1.0));
        assert!(o.stable && o.gait_locked && o.straight_baseline, "F0 {f0}: {:?}", o.strides);
        assert!(o.curvature.unwrap().abs() < 1e-4, "F0 {f0}: {:?}", o.curvature);
        let f = o.stride_frequencies.to_array().map(|x| x.unwrap());
        let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        assert!(hi / lo < 1.001, "F0 {f0}: {f:?}");
    }
}

#[test]
fn the_forelimb_d_reduction_keeps_fore_hind_coordination_under_axial_shift() {
    // Methods: the forelimb D is reduced by the axial shift "to preserve fore-hind temporal
    // coordination under axial shift". Straight walking at a = 1 cm against a = 0, 3-40 cm/s:
    // fore and hind duty factors and the touchdown phase lags within 0.03 (docs/MODEL.md,
    // choice 3). Without axial shift the model walks only from 250 dyn; its values there stand
    // in for slower speeds.
    let slowest = outcome(controls(250.0, 0.0, 0.0, 0.0, 0.0));
    for f0 in [100.0, 330.0, 850.0, 1350.0] {
        let zero = if f0 >= 250.0 { outcome(controls(f0, 0.0, 0.0, 0.0, 0.0)) } else { slowest.clone() };
        let shifted = outcome(controls(f0, 0.0, 0.0, 0.0, 1.0));
        assert!(zero.gait_locked && shifted.gait_locked, "F0 {f0}");
        let (d0, d1) = (zero.duty_factors, shifted.duty_factors);
        for (name, a, b) in [("fore duty", d0.LF, d1.LF), ("hind duty", d0.LH, d1.LH)] {
            assert!((a.unwrap() - b.unwrap()).abs() < 0.03, "F0 {f0}: {name} {a:?} at a = 0, {b:?} at a = 1");
        }
        let (l0, l1) = (zero.phase_lags, shifted.phase_lags);
        for (name, a, b) in [("RF", l0.RF, l1.RF), ("LH", l0.LH, l1.LH), ("RH", l0.RH, l1.RH)] {
            assert!((a.unwrap() - b.unwrap()).abs() < 0.03, "F0 {f0}: {name} lag {a:?} at a = 0, {b:?} at a = 1");
        }
    }
}

#[test]
fn without_axial_shift_walking_is_stable_only_from_about_7_cm_per_s() {
    // docs/MODEL.md: stable for F0 >= 250 dyn (7.4 cm/s) up to the top of the range ...
    assert_speed_rises(0.0, &[250.0, 330.0, 600.0, 1000.0, 1500.0, 2000.0]);
    // ... and slow walking falls, as the paper's Fig. 5 suggests.
    for f0 in [40.0, 100.0, 200.0] {
        let o = outcome(controls(f0, 0.0, 0.0, 0.0, 0.0));
        assert!(!o.stable, "F0 {f0}");
        assert!(o.failure.unwrap().starts_with("support lost"));
    }
}

#[test]
fn speed_is_about_three_stance_limbs_of_propulsion_over_friction() {
    // MODEL-NOTES point 11: v ~ F0 x (mean limbs in stance) / lambda.
    let v = outcome(controls(330.0, 0.0, 0.0, 0.0, 1.0)).speed.unwrap();
    let limbs = v * 100.0 / 330.0;
    assert!((2.8..3.2).contains(&limbs), "{limbs}");
}
