//! `cargo bench`: simulated seconds per wall-clock second for the standard 10-s turning run
//! (propulsion 330 dyn, lateral force 100 dyn, axial shift 1 cm) at the default step, and
//! where the work goes. Medians of repeated runs in one process.

use quadturn::{run, Params, Protocol};
use std::time::Instant;

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn time_runs(p: &Params, protocol: &Protocol, reps: usize) -> (f64, quadturn::Outcome) {
    let mut last = run(p, protocol).unwrap();
    let mut times = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t0 = Instant::now();
        last = std::hint::black_box(run(std::hint::black_box(p), protocol).unwrap());
        times.push(t0.elapsed().as_secs_f64());
    }
    (median(times), last)
}

fn main() {
    let mut p = Params::default();
    p.controls.propulsion = 330.0;
    p.controls.lateral_force = 100.0;
    p.controls.axial_shift = 1.0;
    let protocol = Protocol::for_params(&p).scaled_to(10.0).unwrap();
    let reps = 41;
    // The run simulates its 10-s protocol and, from the shared warm-up, its straight baseline
    // (docs/MODEL.md point 13): that much simulated time per wall second.
    let simulated = 2.0 * protocol.total() - protocol.warmup;
    println!(
        "standard run: propulsion 330 dyn, lateral force 100 dyn, axial shift 1 cm; a 10-s protocol and its straight baseline, {simulated:.2} s simulated"
    );
    println!("{:>10} {:>12} {:>14} {:>8} {:>8} {:>13} {:>12}", "dt (s)", "median (ms)", "x real time", "steps", "events", "trial steps", "curvature");
    for dt in [p.numerics.dt, p.numerics.dt / 2.0, p.numerics.dt / 4.0] {
        let q = Params { numerics: quadturn::model::params::Numerics { dt }, ..p };
        let (t, o) = time_runs(&q, &protocol, reps);
        if dt == p.numerics.dt {
            // For benches/wasm_speed.mjs, which prints the wasm/native ratio of the same run.
            let dir = std::path::Path::new(&std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into())).join("bench");
            let json = format!("{{\"median_s\": {t}, \"curvature\": {}}}\n", o.curvature.unwrap_or(f64::NAN));
            if let Err(e) = std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(dir.join("native_standard_run.json"), json)) {
                eprintln!("cannot write the native median to {}: {e}", dir.display());
            }
        }
        let s = o.stats;
        println!(
            "{:>10} {:>12.3} {:>14.0} {:>8} {:>8} {:>13} {:>12.6}",
            dt,
            t * 1e3,
            simulated / t,
            s.steps,
            s.events_located,
            s.locate_steps,
            o.curvature.unwrap_or(f64::NAN)
        );
    }
    println!("(default step first; each event costs its trial RK4 steps on top of the regular ones)");
}
