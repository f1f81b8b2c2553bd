//! Bodies across mass scales (experiments::scaling, docs/SCALING.md). Under geometric
//! similarity, with friction for dynamic similarity, a scaled body driven by the mouse's
//! controls in body units (propulsion and lateral force in body weights, shifts in body
//! lengths) at the mouse's Froude number, with the step scaled by sqrt(L / g), walks exactly the
//! mouse's gait: any term of the equations that broke similarity would show here. Natively and
//! under Node (wasm).

mod common;
use common::controls;
use quadturn::experiments::scaling::{froude, rule};
use quadturn::{run, Outcome, Params, Protocol};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn outcome(p: &Params) -> Outcome {
    run(p, &Protocol::for_params(p)).unwrap()
}

fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1e-6 * b.abs().max(1e-9), "{what}: {a} vs {b} (relative {:e})", ((a - b) / b).abs());
}

#[test]
fn a_similar_body_at_the_mouses_froude_number_walks_the_mouses_gait() {
    let similar = rule("similar").unwrap();
    for c in [controls(330.0, 0.0, 100.0, 0.0, 1.0), controls(100.0, 0.5, 0.0, 0.0, 1.0), controls(850.0, 0.0, 0.0, 0.3, 0.4)] {
        let mouse_params = Params { controls: c, ..Params::default() };
        let mouse = outcome(&mouse_params);
        assert!(mouse.stable, "{c:?}");
        for mass in [10.0, 300.0] {
            let p = similar.params(mass, &mouse_params).unwrap();
            let o = outcome(&p);
            let what = |x: &str| format!("{mass} g, {c:?}: {x}");
            assert!(o.stable, "{}", what("stable"));
            assert_eq!(o.strides_measured, mouse.strides_measured, "{}", what("strides"));
            close(o.curvature.unwrap() * p.body.length, mouse.curvature.unwrap() * 10.0, &what("curvature x L"));
            close(froude(o.speed.unwrap(), &p.body), froude(mouse.speed.unwrap(), &mouse_params.body), &what("Froude number"));
            let (d, m) = (o.duty_factors, mouse.duty_factors);
            for (a, b, limb) in [(d.LF, m.LF, "LF"), (d.RF, m.RF, "RF"), (d.LH, m.LH, "LH"), (d.RH, m.RH, "RH")] {
                close(a.unwrap(), b.unwrap(), &what(&format!("duty factor {limb}")));
            }
            let k = p.body.length / 10.0;
            close(o.stride_frequency.unwrap() * k.sqrt(), mouse.stride_frequency.unwrap(), &what("stride frequency x sqrt(k)"));
        }
    }
}

#[test]
fn an_allometric_body_is_not_the_mouse_scaled() {
    // The allometric cat's limbs are relatively shorter than its trunk is long: the same
    // controls in body units give another gait, so the study has something to find.
    let mouse_params = Params { controls: controls(330.0, 0.0, 100.0, 0.0, 1.0), ..Params::default() };
    let mouse = outcome(&mouse_params);
    let p = rule("allometric").unwrap().params(4000.0, &mouse_params).unwrap();
    let o = outcome(&p);
    let (a, b) = (o.curvature.unwrap_or(0.0) * p.body.length, mouse.curvature.unwrap() * 10.0);
    assert!((a - b).abs() > 1e-3 * b.abs(), "curvature x L {a} vs the mouse's {b}");
}
