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
    assert!(k.abs() < 1e-3, "F0 {f0} a {a}: curvature {k}");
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
    // With 0.4 cm the same from about 1.8 cm/s: below that, docs/MODEL.md reports a
    // symmetry-broken gait that walks in circles.
    assert_speed_rises(0.4, &[60.0, 150.0, 330.0, 700.0, 1400.0]);
}

#[test]
fn slow_walking_with_a_small_axial_shift_breaks_symmetry() {
    // Recorded in docs/MODEL.md: stable, periodic, and turning with no asymmetry at all.
    let o = outcome(controls(35.0, 0.0, 0.0, 0.0, 0.4));
    assert!(o.stable);
    assert!(o.curvature.unwrap().abs() > 0.01 && o.curvature_spread.unwrap() < 1e-4, "{:?}", o.curvature);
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
