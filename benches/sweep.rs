//! `cargo bench --bench sweep`: one Fig.-5 panel (40 x 40 cells: propulsion 34-1350 dyn x
//! intensity 0 to the paper's maximum, no axial shift) and the Fig.-7 panels (with axial shift),
//! on every core: wall time and CPU time, medians of 5 runs in one process. The process's memo
//! of runs (`experiments::memo`) is emptied before each, so every cell is computed.

mod common;

use common::{median, timed};
use quadturn::experiments::figures::{FIG7_AXIAL, PROPULSION};
use quadturn::experiments::memo;
use quadturn::experiments::sweep::{self, linspace, Kind, Strategy, SweepSpec};
use quadturn::model::params::Params;

fn main() {
    println!("40 x 40 panels on {} threads, median of 5: wall s, CPU s", rayon::current_num_threads());
    for (fig, axial) in [(5, [0.0; 3]), (7, FIG7_AXIAL)] {
        for (i, s) in Strategy::ALL.iter().enumerate() {
            let spec = SweepSpec {
                kind: Kind::Single(*s),
                propulsion: linspace(PROPULSION.0, PROPULSION.1, 40),
                intensity: linspace(0.0, s.max(), 40),
                s: vec![],
                axial_shift: vec![axial[i]],
                base: Params::default(),
                strides: Default::default(),
            };
            let (mut walls, mut cpus) = (Vec::new(), Vec::new());
            for _ in 0..5 {
                memo::clear();
                let (wall, cpu, _) = timed(|| std::hint::black_box(sweep::run(&spec, None, &|_, _| {}).unwrap()));
                walls.push(wall);
                cpus.push(cpu);
            }
            println!("Fig. {fig} {:<14} axial shift {:<4} {:.3} s wall, {:.3} s CPU", s.name(), axial[i], median(walls), median(cpus));
        }
    }
}
