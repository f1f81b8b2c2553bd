//! The readings of the paper's ambiguous points (docs/MODEL.md), compared by the largest stable
//! curvature each strategy reaches at low, medium and high speed for three axial shifts.
//!
//!     cargo run --release --example readings

use quadturn::model::params::{BendingCom, BendingFrame, DisplacementReference, Variant};
use quadturn::{run, Params, Protocol};

/// Largest stable curvature over 20 intensities, with the intensity and duty ratios there.
fn best(variant: Variant, strategy: usize, f0: f64, a: f64) -> String {
    let mut out = (0.0, 0.0, None, None);
    for k in 1..=20 {
        let x = k as f64 / 20.0;
        let mut p = Params { variant, ..Params::default() };
        p.controls.propulsion = f0;
        p.controls.axial_shift = a;
        let v = match strategy {
            0 => {
                p.controls.bending = 2.0 * x;
                2.0 * x
            }
            1 => {
                p.controls.lateral_force = 500.0 * x;
                500.0 * x
            }
            _ => {
                p.controls.lateral_shift = 0.95 * x;
                0.95 * x
            }
        };
        let o = run(&p, &Protocol::for_params(&p)).unwrap();
        if let (true, Some(c)) = (o.stable, o.curvature) {
            if c > out.0 {
                out = (c, v, o.duty_ratio_fore, o.duty_ratio_hind);
            }
        }
    }
    let r = |x: Option<f64>| x.map_or("-".into(), |v| format!("{v:.2}"));
    format!("{:.3} at {:<4} ({}/{})", out.0, out.1, r(out.2), r(out.3))
}

fn main() {
    let names = ["bending (rad)", "lateral force (dyn)", "lateral shift (cm)"];
    let default = Variant::default();
    let mut readings = vec![];
    for dr in [DisplacementReference::Touchdown, DisplacementReference::NominalTarget] {
        readings.push((format!("D from {dr:?}"), Variant { displacement_reference: dr, ..default }, vec![0, 1, 2]));
    }
    for (bf, bc) in [(BendingFrame::Segment, BendingCom::Apex), (BendingFrame::Body, BendingCom::MassCentre), (BendingFrame::Body, BendingCom::Apex)] {
        readings.push((format!("bending {bf:?} frame, COM {bc:?}"), Variant { bending_frame: bf, bending_com: bc, ..default }, vec![0]));
    }
    println!("largest stable curvature (1/cm) at intensity (fore/hind inner:outer duty ratio)");
    for (label, variant, strategies) in readings {
        println!("{label}:");
        for s in strategies {
            for a in [0.0, 0.4, 1.0] {
                let cells: Vec<String> = [100.0, 330.0, 850.0].iter().map(|&f0| best(variant, s, f0, a)).collect();
                println!("  {:<20} a {a:<3}: F0 100: {} | F0 330: {} | F0 850: {}", names[s], cells[0], cells[1], cells[2]);
            }
        }
    }
}
