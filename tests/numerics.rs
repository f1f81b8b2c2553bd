//! Convergence in the step and run-to-run determinism.

mod common;
// The same tests under Node: `wasm-pack test --node` (tests/wasm.rs has the wasm-only ones).
use common::*;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn halving_the_step_changes_speed_and_curvature_by_less_than_one_percent() {
    for c in [controls(330.0, 0.0, 100.0, 0.0, 1.0), controls(100.0, 0.5, 0.0, 0.0, 1.0), controls(850.0, 0.0, 0.0, 0.3, 0.4)] {
        let dt = quadturn::Params::default().numerics.dt;
        let (a, b) = (outcome_at_dt(c, dt), outcome_at_dt(c, dt / 2.0));
        assert!(a.stable && b.stable, "{c:?}");
        let rel = |x: Option<f64>, y: Option<f64>| ((x.unwrap() - y.unwrap()) / y.unwrap()).abs();
        let (dv, dk) = (rel(a.speed, b.speed), rel(a.curvature, b.curvature));
        assert!(dv < 0.01 && dk < 0.01, "{c:?}: speed {dv:e}, curvature {dk:e}");
        // In fact far better: the events are located inside the step.
        assert!(dv < 1e-4 && dk < 1e-3, "{c:?}: speed {dv:e}, curvature {dk:e}");
    }
}

#[test]
fn the_same_inputs_give_the_same_result_bit_for_bit() {
    let c = controls(330.0, 0.2, 100.0, 0.1, 1.0);
    let (a, b) = (outcome(c), outcome(c));
    assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
    assert_eq!(a.footfalls, b.footfalls);
}

/// The standard run, pinned: `tests/wasm.rs` checks the wasm build against the same numbers, so
/// native and wasm agree bit for bit. After a deliberate model change, regenerate the fixture
/// with the command it records.
#[test]
fn the_standard_run_matches_its_fixture_bit_for_bit() {
    let fixture: serde_json::Value = serde_json::from_str(include_str!("fixtures/standard_run.json")).unwrap();
    let o = outcome(controls(330.0, 0.0, 100.0, 0.0, 1.0));
    // Through text, as the fixture was: serde_json's float parsing is not always correctly
    // rounded, and the shortest round-trip text names each double exactly.
    let got: serde_json::Value = serde_json::from_str(&serde_json::to_string(&o).unwrap()).unwrap();
    for key in PINNED_KEYS {
        assert_eq!(got[key], fixture[key], "{key}");
    }
}
