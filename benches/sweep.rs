//! `cargo bench --bench sweep`: wall time of one Fig.-5 panel (40 x 40 cells: propulsion
//! 34-1350 dyn x intensity 0 to the paper's maximum, no axial shift) and of the Fig.-7 panels
//! (with axial shift), on every core; medians of 5 runs in one process.

use quadturn::experiments::figures::{FIG7_AXIAL, PROPULSION};
use quadturn::experiments::sweep::{self, linspace, Kind, Strategy, SweepSpec};
use quadturn::model::params::Params;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    println!("40 x 40 panels on {} threads, median of 5 (s)", rayon::current_num_threads());
    for (fig, axial) in [(5, [0.0; 3]), (7, FIG7_AXIAL)] {
        for (i, s) in Strategy::ALL.iter().enumerate() {
            let spec = SweepSpec {
                kind: Kind::Single(*s),
                propulsion: linspace(PROPULSION.0, PROPULSION.1, 40),
                intensity: linspace(0.0, s.max(), 40),
                s: vec![],
                axial_shift: vec![axial[i]],
                base: Params::default(),
            };
            let times: Vec<f64> = (0..5)
                .map(|_| {
                    let t0 = Instant::now();
                    std::hint::black_box(sweep::run(&spec, None, &|_, _| {}).unwrap());
                    t0.elapsed().as_secs_f64()
                })
                .collect();
            println!("Fig. {fig} {:<14} axial shift {:<4} {:.3}", s.name(), axial[i], median(times));
        }
    }
}
