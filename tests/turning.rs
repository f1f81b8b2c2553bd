//! The three turning strategies turn the way the paper says, and mirror exactly.

mod common;
// The same tests under Node: `wasm-pack test --node` (tests/wasm.rs has the wasm-only ones).
use common::*;
use quadturn::Controls;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn each_strategy_turns_left_where_the_paper_says_it_works() {
    // Body bending at low speed (about 3 cm/s), lateral force at medium speed (10 cm/s),
    // lateral shift at high speed (25 cm/s), each with the axial shift of Fig. 7.
    let cases = [
        ("bending", controls(100.0, 0.8, 0.0, 0.0, 1.0), 0.08),
        ("lateral force", controls(330.0, 0.0, 150.0, 0.0, 1.0), 0.05),
        ("lateral shift", controls(850.0, 0.0, 0.0, 0.3, 0.4), 0.02),
    ];
    for (name, c, min_curvature) in cases {
        let o = outcome(c);
        assert!(o.stable, "{name}: {:?}", o.failure);
        let k = o.curvature.unwrap();
        assert!(k > min_curvature, "{name}: curvature {k}");
        // Forelimbs steer: the inner forelimb stays down longer (Fig. 10).
        assert!(o.duty_ratio_fore.unwrap() > 1.0, "{name}: {:?}", o.duty_ratio_fore);
    }
}

#[test]
fn stronger_asymmetry_turns_more_sharply() {
    let k = |c: Controls| outcome(c).curvature.unwrap();
    assert!(k(controls(330.0, 0.0, 50.0, 0.0, 1.0)) < k(controls(330.0, 0.0, 150.0, 0.0, 1.0)));
    assert!(k(controls(100.0, 0.2, 0.0, 0.0, 1.0)) < k(controls(100.0, 0.5, 0.0, 0.0, 1.0)));
    assert!(k(controls(850.0, 0.0, 0.0, 0.1, 0.4)) < k(controls(850.0, 0.0, 0.0, 0.3, 0.4)));
}

#[test]
fn flipping_every_sign_gives_the_mirror_image_bit_for_bit() {
    let cases = [
        controls(100.0, 0.5, 0.0, 0.0, 1.0),
        controls(330.0, 0.0, 150.0, 0.0, 1.0),
        controls(850.0, 0.0, 0.0, 0.3, 0.4),
        controls(600.0, 0.0, -100.0, 0.2, 0.4), // antagonistic
        controls(330.0, 0.3, 100.0, 0.1, 1.0),
        controls(330.0, 1.5, 0.0, 0.0, 1.0), // falls
    ];
    for c in cases {
        let (l, r) = (outcome(c), outcome(c.mirrored()));
        assert_eq!(l.stable, r.stable, "{c:?}");
        assert_eq!(l.curvature, r.curvature.map(|k| -k), "{c:?}");
        assert_eq!((l.speed, l.curvature_spread, l.stride_frequency), (r.speed, r.curvature_spread, r.stride_frequency));
        assert_eq!((l.duty_ratio_fore, l.duty_ratio_hind), (r.duty_ratio_fore, r.duty_ratio_hind));
        let (dl, dr) = (l.duty_factors, r.duty_factors);
        assert_eq!((dl.LF, dl.RF, dl.LH, dl.RH), (dr.RF, dr.LF, dr.RH, dr.LH));
        assert_eq!(l.failure_detail.map(|f| (f.time, f.reason)), r.failure_detail.map(|f| (f.time, f.reason)));
        // Every footfall is the mirror image: same times, mirrored limbs and positions.
        assert_eq!(l.footfalls.len(), r.footfalls.len());
        for (a, b) in l.footfalls.iter().zip(&r.footfalls) {
            assert_eq!((a.t, a.kind, a.com.x, a.com.y), (b.t, b.kind, b.com.x, -b.com.y));
        }
    }
}
