//! The readings of the extension limit (docs/MODEL.md choice 3) against every statement of the
//! paper they touch, with the axial shift free in 0-1.5 cm:
//!
//! 1. fore-hind coordination: "reducing the forelimb D ... to preserve fore-hind temporal
//!    coordination under axial shift": straight-walking fore and hind duty factors and phase
//!    lags at a = 1 cm against a = 0, 3-40 cm/s;
//! 2. the speed ordering: bending best below 5 cm/s, lateral force at 5-15, lateral shift at
//!    15-40 cm/s (2 cm/s bins of measured speed, largest steady curvature);
//! 3. the axial-shift optima: bending and lateral force saturate near 1 cm, lateral shift peaks
//!    near 0.4 cm (largest steady curvature per axial shift in the strategy's speed band);
//! 4. the forelimb inner/outer duty ratio above 1 in every turn.
//!
//! A third part compares the bending readings (`--bending-frame`, `--bending-com`) on the
//! bending sweep alone.
//!
//!     cargo run --release --example reading_details [-- GRID]
//!
//! GRID (default 24) propulsions from 34 to 1350 dyn by 21 intensities (0 to the paper's
//! maximum) by 16 axial shifts (0 to 1.5 cm) per strategy and reading.

// The sweeps and their confirmation run on threads: native only (`wasm-pack test` builds the
// examples for wasm too, where this one has nothing to run).
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use quadturn::experiments::confirm::{self, best_holding, refine, steps_of};
use quadturn::experiments::sweep::{self, linspace, CellResult, Kind, Strategy, SweepSpec};
use quadturn::model::params::{bending_frame, BendingCom, DisplacementReference, Variant};
use quadturn::{run, Controls, Params, Protocol};

const BIN: f64 = 2.0;
const BANDS: [(f64, f64, Strategy); 3] = [(0.0, 5.0, Strategy::Bending), (5.0, 15.0, Strategy::LateralForce), (15.0, 40.0, Strategy::LateralShift)];

fn straight(variant: Variant, f0: f64, a: f64) -> Option<([f64; 4], [f64; 4])> {
    let p = Params {
        variant,
        controls: Controls { propulsion: f0, axial_shift: a, ..Controls::default() },
        ..Params::default()
    };
    let o = run(&p, &Protocol::for_params(&p)).ok()?;
    if !o.stable || !o.gait_locked {
        return None;
    }
    let d = o.duty_factors.to_array();
    let l = o.phase_lags.to_array();
    Some((d.map(|x| x.unwrap_or(f64::NAN)), l.map(|x| x.unwrap_or(f64::NAN))))
}

/// Part 1: the largest departure, over 3-40 cm/s, of the straight-walking fore and hind duty
/// factors and the RF, LH, RH phase lags at axial shift `a` from their values at a = 0 (at the
/// same propulsion where a = 0 walks, else at the slowest propulsion where it does: 250 dyn).
fn coordination(variant: Variant, a: f64) -> String {
    let speeds = [100.0, 170.0, 250.0, 330.0, 500.0, 700.0, 1000.0, 1350.0];
    let mut zero = None;
    let mut worst = [0.0_f64; 5];
    let mut at_one = String::new();
    for f0 in speeds {
        let z = straight(variant, f0, 0.0).or(zero);
        if z.is_some() && zero.is_none() {
            zero = z;
        }
        let (Some((d0, l0)), Some((d, l))) = (z.or_else(|| straight(variant, 250.0, 0.0)), straight(variant, f0, a)) else {
            return format!("a = {a}: straight walking not a locked walk at {f0} dyn");
        };
        let dev = [d[0] - d0[0], d[2] - d0[2], l[1] - l0[1], l[2] - l0[2], l[3] - l0[3]];
        for (w, x) in worst.iter_mut().zip(dev) {
            if x.abs() > w.abs() {
                *w = x;
            }
        }
        if f0 == 330.0 {
            at_one = format!("at 330 dyn: duty fore {:.3} hind {:.3} (a = 0: {:.3} {:.3}), LH lag {:.3} (a = 0: {:.3})", d[0], d[2], d0[0], d0[2], l[2], l0[2]);
        }
    }
    format!(
        "a = {a}: largest change from a = 0 over 3-40 cm/s: duty fore {:+.3}, hind {:+.3}; phase lag RF {:+.3}, LH {:+.3}, RH {:+.3}; {at_one}",
        worst[0], worst[1], worst[2], worst[3], worst[4]
    )
}

fn spec_of(variant: Variant, s: Strategy, grid: usize) -> SweepSpec {
    SweepSpec {
        kind: Kind::Single(s),
        propulsion: linspace(34.0, 1350.0, grid),
        intensity: linspace(0.0, s.max(), 21),
        s: vec![],
        axial_shift: linspace(0.0, 1.5, 16),
        base: Params { variant, ..Params::default() },
        strides: Default::default(),
    }
}

fn sweep_of(variant: Variant, s: Strategy, grid: usize) -> Vec<CellResult> {
    sweep::run(&spec_of(variant, s, grid), None, &|_, _| {}).expect("valid sweep")
}

fn in_band(c: &CellResult, lo: f64, hi: f64) -> bool {
    c.speed.is_some_and(|v| ((v / BIN).floor() + 0.5) * BIN >= lo && ((v / BIN).floor() + 0.5) * BIN < hi)
}

fn turning(variant: Variant, grid: usize) {
    let setup = confirm::Setup { base: Params { variant, ..Params::default() }, strides: Default::default() };
    let sets: Vec<Vec<CellResult>> = Strategy::ALL.iter().map(|&s| sweep_of(variant, s, grid)).collect();
    // Largest steady curvature per 2 cm/s bin, each confirmed with the protocol doubled.
    let per_bin: Vec<Vec<f64>> = sets
        .iter()
        .map(|c| {
            let mut v = vec![0.0; 25];
            for p in confirm::envelope(&setup, &c.iter().collect::<Vec<_>>(), BIN).expect("valid runs") {
                let b = (p.speed / BIN).floor() as usize;
                if b < v.len() {
                    v[b] = p.curvature;
                }
            }
            v
        })
        .collect();
    // 2. The speed ordering.
    for (lo, hi, expected) in BANDS {
        let mut wins = [0; 3];
        for b in 0..25 {
            let centre = (b as f64 + 0.5) * BIN;
            if centre < lo || centre >= hi {
                continue;
            }
            let ks: Vec<f64> = per_bin.iter().map(|v| v[b]).collect();
            if let Some((i, _)) = ks.iter().enumerate().filter(|(_, k)| **k > 0.0).max_by(|a, b| a.1.total_cmp(b.1)) {
                wins[i] += 1;
            }
        }
        // Each strategy's largest curvature in the band, confirmed and refined.
        let refined: Vec<String> = Strategy::ALL
            .iter()
            .enumerate()
            .map(|(i, &s)| {
                let steps = steps_of(&spec_of(variant, s, grid), true);
                match refine(Kind::Single(s), &setup, &sets[i], steps, &|c| in_band(c, lo, hi)).expect("valid runs") {
                    Some(m) => {
                        let c = &m.best.cell.controls;
                        format!(
                            "{:.3} -> {:.3} (F0 {:.0}, {} {:.3}, a {:.2}, {:.1} cm/s{})",
                            m.grid.steady_curvature().unwrap_or(0.0),
                            m.best.steady_curvature().unwrap_or(0.0),
                            c.propulsion,
                            s.name(),
                            m.best.cell.intensity,
                            c.axial_shift,
                            m.best.speed.unwrap_or(0.0),
                            if m.converged { "" } else { ", not converged" }
                        )
                    }
                    None => "none".into(),
                }
            })
            .collect();
        let bins_in = wins.iter().sum::<usize>();
        println!(
            "  {lo}-{hi} cm/s (paper: {}): bins won bending {} / lateral force {} / lateral shift {} of {bins_in}; largest (grid -> refined) bending {} | lateral force {} | lateral shift {}",
            expected.name(),
            wins[0],
            wins[1],
            wins[2],
            refined[0],
            refined[1],
            refined[2]
        );
    }
    let winners: Vec<String> = (0..20)
        .filter_map(|b| {
            let ks: Vec<f64> = per_bin.iter().map(|v| v[b]).collect();
            let (i, k) = ks.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
            (*k > 0.0).then(|| format!("{}:{}", b as f64 * BIN, ["B", "F", "S"][i]))
        })
        .collect();
    println!("  winner by bin (lower edge cm/s: B bending, F lateral force, S lateral shift): {}", winners.join(" "));
    // 3. The axial-shift optima, each strategy in its own speed band (best cell that holds).
    for (i, (lo, hi, s)) in BANDS.iter().enumerate() {
        let by_a: Vec<(f64, f64)> = linspace(0.0, 1.5, 16)
            .into_iter()
            .map(|a| {
                let (found, _) = best_holding(&setup, sets[i].iter().filter(|c| c.cell.controls.axial_shift == a && in_band(c, *lo, *hi))).expect("valid runs");
                (a, found.map_or(0.0, |(c, _)| c.steady_curvature().unwrap_or(0.0)))
            })
            .collect();
        let (a_best, k_best) = by_a.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or((0.0, 0.0));
        let a_90 = by_a.iter().find(|x| x.1 >= 0.9 * k_best).map_or(f64::NAN, |x| x.0);
        let row: Vec<String> = by_a.iter().map(|(a, k)| format!("{a:.1}:{k:.3}")).collect();
        println!("  {} in {lo}-{hi} cm/s by axial shift: {}; best {k_best:.3} at a = {a_best:.1}, 90% of it first at a = {a_90:.1}", s.name(), row.join(" "));
    }
    // 4. The forelimb ratio.
    for (i, s) in Strategy::ALL.iter().enumerate() {
        let turns: Vec<(f64, f64)> = sets[i].iter().filter_map(|c| Some((c.steady_curvature()?, c.duty_ratio_fore?))).filter(|(k, _)| *k > 0.002).collect();
        let above = turns.iter().filter(|(_, r)| *r > 1.0).count();
        println!(
            "  {}: forelimb ratio > 1 in {above} of {} steady turns above 0.002 /cm ({:.0}%)",
            s.name(),
            turns.len(),
            100.0 * above as f64 / turns.len().max(1) as f64
        );
    }
}

fn main() {
    let grid: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(24);
    let default = Variant::default();
    let readings =
        [("touchdown", DisplacementReference::Touchdown), ("nominal-target", DisplacementReference::NominalTarget), ("hybrid", DisplacementReference::Hybrid)];
    for (name, dr) in readings {
        let variant = Variant { displacement_reference: dr, ..default };
        println!("## --displacement-reference {name}");
        println!("1. fore-hind coordination in straight walking");
        for a in [0.4, 1.0, 1.5] {
            println!("  {}", coordination(variant, a));
        }
        println!("2-4. turning, {grid} propulsions x 21 intensities x 16 axial shifts per strategy");
        turning(variant, grid);
    }
    println!("## bending readings (default extension limit), bending sweep");
    for (bf, bc) in [
        (bending_frame::SEGMENT, BendingCom::MassCentre),
        (bending_frame::SEGMENT, BendingCom::Apex),
        (bending_frame::BODY, BendingCom::MassCentre),
        (bending_frame::BODY, BendingCom::Apex),
    ] {
        let variant = Variant { bending_frame: bf, bending_com: bc, ..default };
        let cells = sweep_of(variant, Strategy::Bending, grid);
        let setup = confirm::Setup { base: Params { variant, ..Params::default() }, strides: Default::default() };
        let (all, _) = best_holding(&setup, cells.iter()).expect("valid runs");
        let (low, _) = best_holding(&setup, cells.iter().filter(|c| in_band(c, 0.0, 5.0))).expect("valid runs");
        let k = |x: Option<(&CellResult, f64)>| x.map_or(0.0, |(c, _)| c.steady_curvature().unwrap_or(0.0));
        let right = cells.iter().filter_map(|c| c.steady_curvature()).fold(0.0, f64::min);
        println!(
            "  frame share {bf}, COM {bc:?}: largest left turn {:.3} /cm ({:.3} below 5 cm/s); most negative steady curvature {right:.3} /cm",
            k(all),
            k(low)
        );
    }
}
