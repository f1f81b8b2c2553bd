//! Each preset of the page is in the regime it names (experiments::presets): straight walking is
//! straight; each turning preset turns steadily left, sharper than a 20-cm radius, at a speed in
//! the band where the paper finds its strategy best; bending plus lateral force turns sharper
//! than the same bend alone. Natively and under Node (wasm).

mod common;
use common::outcome;
use quadturn::experiments::presets::{preset, Regime, MIN_TURN_CURVATURE, PRESETS, STRAIGHT_CURVATURE};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn every_preset_is_in_the_regime_it_names() {
    for p in &PRESETS {
        let o = outcome(p.controls);
        assert!(o.stable, "{}: {:?}", p.id, o.failure);
        let v = o.speed.unwrap();
        match p.regime {
            Regime::Straight => {
                let k = o.curvature.unwrap();
                assert!(k.abs() < STRAIGHT_CURVATURE, "{}: curvature {k}", p.id);
            }
            Regime::Turn { low, high } => {
                let k = o.steady_curvature().unwrap_or_else(|| panic!("{}: not a steady turn: {o:?}", p.id));
                assert!(k > MIN_TURN_CURVATURE, "{}: curvature {k}", p.id);
                assert!((low..high).contains(&v), "{}: {v} cm/s outside [{low}, {high})", p.id);
            }
        }
    }
}

#[test]
fn bending_plus_lateral_force_turns_sharper_than_the_same_bend_alone() {
    let pair = preset("bending-lateral-force").unwrap().controls;
    let k = |c| outcome(c).steady_curvature().unwrap();
    let (both, bend) = (k(pair), k(quadturn::Controls { lateral_force: 0.0, ..pair }));
    assert!(both > 1.15 * bend, "pair {both} vs the same bend alone {bend}");
}

/// A preset as the page runs it: its start (three strides straight, three of ramp, then slewed
/// controls, `interactive::Steering`) for `seconds`; whether it is still up, and the curvature of
/// its last three LF touchdowns.
fn as_on_the_page(c: quadturn::Controls, seconds: f64) -> (bool, Option<f64>) {
    use quadturn::model::interactive::Steering;
    use quadturn::model::metrics::recent;
    use quadturn::model::protocol::CONTROL_PERIOD;
    let params = quadturn::Params { controls: c, ..quadturn::Params::default() };
    let start = quadturn::Params { controls: c.with_asymmetry_gain(0.0), ..params };
    let mut sim = quadturn::Simulation::with_start(&start, c.turn_sign()).unwrap();
    let mut steering = Steering::new(&params);
    while sim.time() < seconds && sim.failure().is_none() {
        sim.set_controls(steering.update(sim.time(), CONTROL_PERIOD)).unwrap();
        sim.advance(CONTROL_PERIOD);
    }
    (sim.failure().is_none(), recent(sim.events(), quadturn::Limb::LF, 3).and_then(|w| w.curvatures.last().copied()))
}

#[test]
fn every_preset_walks_from_the_pages_shorter_start_into_the_same_turn() {
    for p in &PRESETS {
        let (up, k) = as_on_the_page(p.controls, 40.0);
        assert!(up, "{}: falls on the page", p.id);
        let (k, want) = (k.unwrap(), outcome(p.controls).curvature.unwrap());
        assert!((k - want).abs() <= 0.05 * want.abs() + 1e-6, "{}: {k} on the page, {want} by the protocol", p.id);
    }
}

/// The page shows a preset on its sliders and gives the model what they show (a range input
/// snaps to min + k step; the turning sliders, www/js/controls/sliders.js, run from 0 toward the
/// turn): a value off a slider's step would run something else on the page (15 dyn of lateral
/// force ran as 20 and fell at 19 s).
#[test]
fn every_preset_sits_on_its_sliders_steps() {
    use quadturn::model::params::{Group, ParamId, TABLE};
    for p in &PRESETS {
        let params = quadturn::Params { controls: p.controls, ..quadturn::Params::default() };
        for s in TABLE.iter().filter(|s| s.group == Group::Controls) {
            let turning = matches!(s.id, ParamId::Bending | ParamId::LateralForce | ParamId::LateralShift);
            let (value, min) = if turning { (params.get(s.id).abs(), 0.0) } else { (params.get(s.id), s.min) };
            let steps = (value - min) / s.step;
            assert!((steps - steps.round()).abs() < 1e-6, "{}: {} = {} is not on its slider's {} {} steps", p.id, s.name, params.get(s.id), s.step, s.unit);
        }
    }
}
