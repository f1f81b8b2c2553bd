//! Does the integration step change the answer? Runs a grid of turning runs (three strategies,
//! five propulsions, five intensities, three axial shifts) at two steps and reports where the
//! stable/failed verdict or the curvature differ. docs/MODEL.md quotes its output.
//!
//!     cargo run --release --example step_check -- 0.002 0.0005

use quadturn::{run, Params, Protocol};

fn main() {
    let dts: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let (coarse, fine) = match dts[..] {
        [a, b] => (a, b),
        _ => (Params::default().numerics.dt, Params::default().numerics.dt / 4.0),
    };
    let (mut agree, mut total, mut worst) = (0, 0, 0.0f64);
    for strategy in ["bending", "lateral-force", "lateral-shift"] {
        for f0 in [60.0, 150.0, 330.0, 700.0, 1300.0] {
            for k in 1..=5 {
                for a in [0.0, 0.4, 1.0] {
                    let x = k as f64 / 5.0;
                    let mut p = Params::default();
                    p.controls.propulsion = f0;
                    p.controls.axial_shift = a;
                    match strategy {
                        "bending" => p.controls.bending = x,
                        "lateral-force" => p.controls.lateral_force = 400.0 * x,
                        _ => p.controls.lateral_shift = 0.6 * x,
                    }
                    let protocol = Protocol::for_params(&p);
                    let at = |dt: f64| run(&Params { numerics: quadturn::model::params::Numerics { dt }, ..p }, &protocol).unwrap();
                    let (a1, a2) = (at(coarse), at(fine));
                    total += 1;
                    let label = format!("{strategy} {} F0 {f0} a {a}", x);
                    if a1.stable == a2.stable {
                        agree += 1;
                    } else {
                        println!("verdict differs: {label}: {:?} vs {:?}", a1.failure, a2.failure);
                    }
                    if let (Some(k1), Some(k2)) = (a1.curvature, a2.curvature) {
                        let e = (k1 - k2).abs() / k2.abs().max(1e-3);
                        worst = worst.max(e);
                        if e > 0.01 {
                            println!("curvature differs by {:.1}%: {label} (spread {:?})", 100.0 * e, a2.curvature_spread);
                        }
                    }
                }
            }
        }
    }
    println!("dt {coarse} vs {fine}: {agree}/{total} runs agree on stability; largest curvature difference {:.2e} (relative, floor 1e-3/cm)", worst);
}
