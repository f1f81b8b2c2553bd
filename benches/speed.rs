//! `cargo bench --bench speed`: the standard 10-s turning run (propulsion 330 dyn, lateral force
//! 100 dyn, axial shift 1 cm) at the default step and two finer ones: wall time (natively the
//! straight baseline runs beside the turn on a second thread), CPU time (all threads: the cost
//! on one core, which is what a sweep pays per cell and what wasm, on one thread, compares
//! with), and where the work goes. Medians of repeated runs in one process.

mod common;

use common::{median, timed};
use quadturn::{run, Params, Protocol};

fn main() {
    let mut p = Params::default();
    p.controls.propulsion = 330.0;
    p.controls.lateral_force = 100.0;
    p.controls.axial_shift = 1.0;
    let protocol = Protocol::for_params(&p).scaled_to(10.0).unwrap();
    let reps = 41;
    // The run simulates its 10-s protocol and, from the shared warm-up, its straight baseline
    // (docs/MODEL.md point 13).
    let simulated = 2.0 * protocol.total() - protocol.warmup;
    println!(
        "standard run: propulsion 330 dyn, lateral force 100 dyn, axial shift 1 cm; a 10-s protocol and its straight baseline, {simulated:.2} s simulated"
    );
    println!(
        "{:>7} {:>10} {:>13} {:>9} {:>14} {:>6} {:>7} {:>12} {:>10}",
        "dt (s)", "wall (ms)", "x real time", "CPU (ms)", "x on one core", "steps", "events", "trial steps", "curvature"
    );
    for dt in [p.numerics.dt, p.numerics.dt / 2.0, p.numerics.dt / 4.0] {
        let q = Params { numerics: quadturn::model::params::Numerics { dt }, ..p };
        let mut last = run(&q, &protocol).unwrap();
        let (mut walls, mut cpus) = (Vec::with_capacity(reps), Vec::with_capacity(reps));
        for _ in 0..reps {
            let (wall, cpu, o) = timed(|| std::hint::black_box(run(std::hint::black_box(&q), &protocol).unwrap()));
            walls.push(wall);
            cpus.push(cpu);
            last = o;
        }
        let (wall, cpu) = (median(walls), median(cpus));
        if dt == p.numerics.dt {
            // For benches/wasm_speed.mjs, which prints the wasm/native ratio of the same run.
            let dir = std::path::Path::new(&std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into())).join("bench");
            let json = format!("{{\"median_s\": {wall}, \"cpu_s\": {cpu}, \"curvature\": {}}}\n", last.curvature.unwrap_or(f64::NAN));
            if let Err(e) = std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(dir.join("native_standard_run.json"), json)) {
                eprintln!("cannot write the native median to {}: {e}", dir.display());
            }
        }
        let s = last.stats;
        println!(
            "{:>7} {:>10.3} {:>13.0} {:>9.3} {:>14.0} {:>6} {:>7} {:>12} {:>10.6}",
            dt,
            wall * 1e3,
            protocol.total() / wall,
            cpu * 1e3,
            simulated / cpu,
            s.steps,
            s.events_located,
            s.locate_steps,
            last.curvature.unwrap_or(f64::NAN)
        );
    }
    println!("(x real time: the protocol's 10 s over the wall time; x on one core: the {simulated:.2} s simulated over the CPU time; steps of the turn alone, default step first)");
}
