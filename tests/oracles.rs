//! Independent oracles: numbers written down from their sources (docs/MODEL.md, docs/SCALING.md
//! and the papers they cite), not computed by the code under test, so that a wrong constant or a
//! forgotten factor shows even where two front doors share the code (docs/TESTING.md). Each test
//! names the mutation of scripts/mutants.sh it kills. Natively and under Node (wasm).

mod common;
use common::controls;
use quadturn::experiments::scaling::{froude, rule, scale_controls, speed_at_froude, time_scale};
use quadturn::model::params::{spec, Body, ParamId};
use quadturn::model::protocol::control_period;
use quadturn::{run, Outcome, Params, Protocol};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!((got - want).abs() <= rel * want.abs(), "{what}: {got} where {want} belongs (relative {:e})", ((got - want) / want).abs());
}

fn outcome(p: &Params) -> Outcome {
    run(p, &Protocol::for_params(p)).unwrap()
}

/// Mutation `straight-tolerance` (metrics::STRAIGHT_TOLERANCE 1e-4 -> 1e-2). At 44 dyn with a
/// 0.35 cm axial shift the straight walk settles into a gait that circles at about 3e-4 /cm:
/// above 1e-4 /cm, so it is no straight baseline, and a turn from it is no steady turn.
#[test]
fn a_baseline_circling_at_a_few_ten_thousandths_per_cm_is_not_straight() {
    let o = outcome(&Params { controls: controls(44.0, 0.0, 0.0, 0.0, 0.35), ..Params::default() });
    assert!(o.stable, "{o:?}");
    let k = o.straight_curvature.expect("a measured baseline").abs();
    assert!(k > 1e-4 && k < 1e-2, "the baseline circles between the tolerance and the mutation's: {k}");
    assert!(!o.straight_baseline, "|curvature| {k} above 1e-4 /cm is not straight");
    assert!(!o.steady, "a run from a baseline that is not straight is not steady");
    // And a baseline that does walk straight is one (the rule is not simply "never").
    let s = outcome(&Params { controls: controls(330.0, 0.0, 0.0, 0.0, 1.0), ..Params::default() });
    assert!(s.straight_baseline && s.straight_curvature.unwrap().abs() <= 1e-4, "{s:?}");
}

/// Mutations `width-exponent` (0.375 -> 1/3) and `limb-exponent`, `trunk-exponent`: every
/// rule's exponents as its sources give them, and its body at two masses by value. Similarity:
/// lengths m^(1/3). Limbs m^0.35 (Alexander, Jayes, Maloiy and Wathuta 1979). Trunk length m^0.25
/// and diameter m^0.375 (McMahon 1973, 1975). Friction for the limb's pendulum time:
/// lambda = lambda0 (m/m0) sqrt(H0/H); per weight: lambda0 m/m0.
#[test]
fn each_scaling_rule_has_its_sources_exponents_and_bodies_at_two_masses() {
    let third = 1.0 / 3.0;
    for (name, trunk, limb, width, pendulum) in [
        ("similar", third, third, third, true),
        ("allometric", 0.25, 0.35, 0.375, true),
        ("allometric-per-weight", 0.25, 0.35, 0.375, false),
        ("limbs", third, 0.35, third, true),
        ("trunk", 0.25, third, third, true),
        ("width", third, third, 0.375, true),
        ("per-weight", third, third, third, false),
    ] {
        let r = rule(name).unwrap();
        assert_eq!((r.trunk, r.limb, r.width), (trunk, limb, width), "{name}");
        for mass in [300.0, 4000.0] {
            let x: f64 = mass / 25.0;
            let b = r.body(mass).unwrap();
            let what = |q: &str| format!("{name} at {mass} g: {q}");
            close(b.length, 10.0 * x.powf(trunk), 1e-12, &what("length"));
            close(b.max_displacement, 5.0 * x.powf(trunk), 1e-12, &what("D = L/2"));
            close(b.height, 3.0 * x.powf(limb), 1e-12, &what("height"));
            close(b.half_width, x.powf(width), 1e-12, &what("half width"));
            let friction = if pendulum { 100.0 * x / x.powf(limb).sqrt() } else { 100.0 * x };
            close(b.friction, friction, 1e-12, &what("friction"));
            assert_eq!((b.mass, b.gravity), (mass, 1000.0), "{}", what("mass and gravity"));
        }
    }
    // The allometric cat by value (4000 g, 160 mouse masses): 160^0.25 = 3.5566, 160^0.35 =
    // 5.9080, 160^0.375 = 6.7073.
    let cat = rule("allometric").unwrap().body(4000.0).unwrap();
    close(cat.length, 35.566, 1e-4, "the allometric cat's length");
    close(cat.height, 17.724, 1e-4, "its height");
    close(cat.half_width, 6.7073, 1e-4, "its half width");
}

/// Mutations `dt-unscaled` and `tick-unscaled`: a scaled body's step and control tick by value.
/// The step follows the limb's pendulum time sqrt(H/g), the protocol's tick sqrt(L/g).
#[test]
fn a_scaled_bodys_step_and_control_tick_by_value() {
    let base = Params::default();
    let dt0 = base.numerics.dt;
    assert_eq!(control_period(&base.body), 0.01, "Table 1's tick");
    // Similar at 200 g: every length x 2, so both times x sqrt(2).
    let p = rule("similar").unwrap().params(200.0, &base).unwrap();
    close(p.numerics.dt, dt0 * std::f64::consts::SQRT_2, 1e-12, "dt at 200 g");
    close(control_period(&p.body), 0.01 * std::f64::consts::SQRT_2, 1e-12, "tick at 200 g");
    // Allometric at 4000 g: H x 160^0.35 = 5.9080, L x 160^0.25 = 3.5566.
    let cat = rule("allometric").unwrap().params(4000.0, &base).unwrap();
    close(cat.numerics.dt, dt0 * 5.9080f64.sqrt(), 1e-4, "dt of the allometric cat");
    close(control_period(&cat.body), 0.01 * 3.5566f64.sqrt(), 1e-4, "tick of the allometric cat");
}

/// Mutations `weight-without-g`, `froude-without-g`, `tick-without-g`: every quantity that
/// depends on g, at g = 2000 cm/s^2. Body weight m g doubles, so do the ranges of the forces;
/// the Froude number v^2/(g H) halves; the tick sqrt(L/g) and the step sqrt(H/g) shrink by
/// sqrt(2).
#[test]
fn what_depends_on_g_at_twice_the_gravity() {
    let mouse = Body::default();
    let heavy = Body { gravity: 2000.0, ..mouse };
    for id in [ParamId::Propulsion, ParamId::LateralForce] {
        let s = spec(id);
        let ((lo, hi), (lo2, hi2)) = (s.range_for(&mouse), s.range_for(&heavy));
        assert_eq!((lo2, hi2), (2.0 * lo, 2.0 * hi), "{}'s range in body weights", s.name);
    }
    for id in [ParamId::Bending, ParamId::LateralShift, ParamId::AxialShift] {
        assert_eq!(spec(id).range_for(&heavy), spec(id).range_for(&mouse), "{:?} does not depend on g", id);
    }
    let c = scale_controls(&controls(330.0, 0.4, 100.0, 0.3, 1.0), &mouse, &heavy);
    assert_eq!((c.propulsion, c.lateral_force, c.bending, c.lateral_shift, c.axial_shift), (660.0, 200.0, 0.4, 0.3, 1.0));
    close(froude(10.0, &mouse), 100.0 / 3000.0, 1e-12, "Froude number at g 1000");
    close(froude(10.0, &heavy), 100.0 / 6000.0, 1e-12, "Froude number at g 2000");
    close(speed_at_froude(100.0 / 6000.0, &heavy), 10.0, 1e-12, "speed at that Froude number");
    close(control_period(&heavy), 0.01 / std::f64::consts::SQRT_2, 1e-12, "tick at g 2000");
    close(time_scale(&heavy), (3.0f64 / 2000.0).sqrt(), 1e-12, "pendulum time at g 2000");
}

/// The same at g = 2000 as a run: the mouse with twice the gravity, forces in body weights,
/// friction for the same ratio of friction time to pendulum time (x sqrt 2) and the step scaled
/// by the pendulum time, walks the mouse's gait at the mouse's Froude number: the same curvature
/// and duty factors, speed and stride frequency x sqrt(2).
#[test]
fn a_mouse_under_twice_the_gravity_keeps_its_gait_at_equal_froude_number() {
    let r2 = std::f64::consts::SQRT_2;
    for c in [controls(330.0, 0.0, 100.0, 0.0, 1.0), controls(100.0, 0.5, 0.0, 0.0, 1.0)] {
        let p = Params { controls: c, ..Params::default() };
        let body = Body { gravity: 2000.0, friction: p.body.friction * r2, ..p.body };
        let mut q = Params { body, controls: scale_controls(&c, &p.body, &body), ..p };
        q.numerics.dt = p.numerics.dt / r2;
        let (a, b) = (outcome(&p), outcome(&q));
        assert!(a.stable && b.stable, "{c:?}");
        assert_eq!(a.strides_measured, b.strides_measured, "{c:?}");
        close(b.curvature.unwrap(), a.curvature.unwrap(), 1e-6, &format!("{c:?}: curvature"));
        close(froude(b.speed.unwrap(), &q.body), froude(a.speed.unwrap(), &p.body), 1e-6, &format!("{c:?}: Froude number"));
        close(b.stride_frequency.unwrap(), a.stride_frequency.unwrap() * r2, 1e-6, &format!("{c:?}: stride frequency"));
        close(b.duty_factors.LF.unwrap(), a.duty_factors.LF.unwrap(), 1e-6, &format!("{c:?}: duty factor"));
    }
}
