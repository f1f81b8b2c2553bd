//! The paper's qualitative claims that this implementation reproduces (docs/REPRODUCTION.md),
//! asserted on small grids so that a change that breaks one fails CI.

use quadturn::experiments::sweep::{run_group, Cell, CellResult, Strategy};
use quadturn::{Controls, Params};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Results over intensities of one strategy at one propulsion and axial shift.
fn column(s: Strategy, propulsion: f64, axial_shift: f64, intensities: &[f64]) -> Vec<CellResult> {
    let cells: Vec<Cell> = intensities
        .iter()
        .enumerate()
        .map(|(index, &x)| {
            let mut c = Controls { propulsion, axial_shift, ..Controls::default() };
            s.apply(&mut c, x);
            Cell { index, controls: c, intensity: x, s: None }
        })
        .collect();
    run_group(&Params::default(), &Default::default(), &cells).unwrap()
}

fn steps(max: f64, n: usize) -> Vec<f64> {
    (1..=n).map(|i| max * i as f64 / n as f64).collect()
}

/// Largest steady left-turn curvature in a column.
fn best(r: &[CellResult]) -> f64 {
    r.iter().filter_map(|c| c.steady_curvature()).fold(0.0, f64::max)
}

/// Each strategy at its representative axial shift (Fig. 7): 1, 1 and 0.4 cm.
fn best_of(s: Strategy, propulsion: f64) -> f64 {
    let (axial, grid) = match s {
        Strategy::Bending => (1.0, steps(1.2, 12)),
        Strategy::LateralForce => (1.0, steps(500.0, 20)),
        Strategy::LateralShift => (0.4, steps(0.95, 19)),
    };
    best(&column(s, propulsion, axial, &grid))
}

#[test]
fn each_strategy_is_best_in_its_speed_range() {
    // About 3, 10 and 25 cm/s.
    let table: Vec<[f64; 3]> = [100.0, 330.0, 850.0].iter().map(|&f0| Strategy::ALL.map(|s| best_of(s, f0))).collect();
    let [b, f, s] = table[0];
    assert!(b > f && b > s, "low speed: bending best, got {:?}", table[0]);
    let [b, f, s] = table[1];
    assert!(f > b && f > s, "medium speed: lateral force best, got {:?}", table[1]);
    let [b, f, s] = table[2];
    assert!(s > f && s > b, "high speed: lateral shift best, got {:?}", table[2]);
}

#[test]
fn axial_shift_is_what_makes_slow_turns_possible() {
    // Without it nothing walks at 3 cm/s (Fig. 5); with 1 cm bending turns sharply (Fig. 7A).
    let grid = steps(1.0, 10);
    assert_eq!(best(&column(Strategy::Bending, 100.0, 0.0, &grid)), 0.0);
    assert!(best(&column(Strategy::Bending, 100.0, 1.0, &grid)) > 0.08);
    assert_eq!(best(&column(Strategy::LateralForce, 100.0, 0.0, &steps(500.0, 10))), 0.0);
}

#[test]
fn lateral_shift_prefers_a_small_axial_shift_at_high_speed() {
    let grid = steps(0.95, 19);
    let at = |a: f64| best(&column(Strategy::LateralShift, 850.0, a, &grid));
    assert!(at(0.4) > at(1.0), "0.4 cm {} vs 1 cm {}", at(0.4), at(1.0));
}

#[test]
fn at_one_cm_of_axial_shift_bending_plus_a_little_lateral_force_beats_either_alone() {
    // At about 3 cm/s with a = 1 cm (Fig. 9A's synergy, on a small grid): bending alone turns at
    // about 0.1 /cm at most and lateral force alone at 0.05, before each tips the body over; a bend
    // of 0.8-0.95 rad with 10-20 dyn of lateral force turns at about 0.15 /cm.
    let f0 = 100.0;
    let bending = best(&column(Strategy::Bending, f0, 1.0, &steps(1.2, 24)));
    let lateral = best(&column(Strategy::LateralForce, f0, 1.0, &steps(100.0, 10)));
    assert!((0.09..0.12).contains(&bending) && lateral < bending, "bending alone {bending}, lateral force alone {lateral}");
    let mut cells = Vec::new();
    for bend in [0.8, 0.85, 0.9, 0.95] {
        for push in [10.0, 20.0] {
            let controls = Controls { propulsion: f0, bending: bend, lateral_force: push, axial_shift: 1.0, ..Controls::default() };
            cells.push(Cell { index: cells.len(), controls, intensity: bend, s: None });
        }
    }
    let pair = run_group(&Params::default(), &Default::default(), &cells).unwrap();
    let mixed = best(&pair);
    assert!(mixed > 1.3 * bending, "best mixture {mixed}, bending alone {bending}");
}

#[test]
fn the_inner_forelimb_stays_down_longer_the_sharper_the_turn() {
    for (s, f0, a, grid) in [
        (Strategy::Bending, 100.0, 1.0, steps(0.6, 6)),
        (Strategy::LateralForce, 330.0, 1.0, steps(250.0, 5)),
        (Strategy::LateralShift, 850.0, 0.4, steps(0.5, 5)),
    ] {
        let turns: Vec<(f64, f64)> =
            column(s, f0, a, &grid).iter().filter_map(|c| Some((c.steady_curvature()?, c.duty_ratio_fore?))).filter(|(k, _)| *k > 0.01).collect();
        assert!(turns.len() >= 3, "{s:?}: {turns:?}");
        for w in turns.windows(2) {
            assert!(w[0].1 > 1.0 && w[1].1 > w[0].1 - 1e-3, "{s:?}: ratio must exceed 1 and rise: {turns:?}");
        }
    }
}

#[test]
fn hindlimb_patterns_differ_by_strategy() {
    // Bending: the inner hindlimb's duty factor falls below the outer's as the turn sharpens;
    // lateral shift: at sharp turns the hindlimb ratio exceeds the forelimb ratio (Fig. 10).
    let bend = column(Strategy::Bending, 330.0, 1.0, &[0.1, 0.3]);
    let (h1, h3) = (bend[0].duty_ratio_hind.unwrap(), bend[1].duty_ratio_hind.unwrap());
    assert!(h3 < h1 && h3 < 1.0, "bending hind ratios {h1} -> {h3}");
    let shift = column(Strategy::LateralShift, 850.0, 0.4, &[0.5]);
    let c = &shift[0];
    assert!(c.steady_curvature().is_some());
    assert!(c.duty_ratio_hind.unwrap() > c.duty_ratio_fore.unwrap(), "{:?} {:?}", c.duty_ratio_hind, c.duty_ratio_fore);
}

/// The statements the default reading meets on `quadturn claims --quick`'s grids (docs/MODEL.md,
/// the scorecard's first column): a change that breaks one of them fails here, by its name.
#[cfg(not(target_arch = "wasm32"))]
const HOLD_ON_QUICK_GRIDS: [&str; 18] = [
    "bending-low-speed",
    "ranking",
    "lateral-force-at-medium-speed",
    "no-shift-no-sharp-turns",
    "bending-needs-axial-shift",
    "bending-saturates-near-1cm",
    "lateral-force-saturates-near-1cm",
    "lateral-shift-peaks-near-0.4cm",
    "lateral-force-lateral-shift-bridge",
    "scale",
    "forelimb-ratio",
    "hindlimb-ratio-bending",
    "hindlimb-ratio-lateral-force",
    "lateral-shift-swing-overlap",
    "fore-hind-coordination",
    "axial-shift-cadence",
    "stride-control-widens",
    "mirror-symmetry",
];

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_papers_statements_hold_on_the_quick_grids() {
    use quadturn::experiments::claims::{evaluate, Grids, Verdict};
    let report = evaluate(&Params::default(), &Grids::quick(), &|_| {}).unwrap();
    assert_eq!(report.claims.len(), 25, "{:?}", report.claims.iter().map(|c| c.id).collect::<Vec<_>>());
    for id in HOLD_ON_QUICK_GRIDS {
        let c = report.get(id).unwrap_or_else(|| panic!("no statement {id}"));
        assert_eq!(c.verdict, Verdict::Holds, "{id}: {} (rule: {})", c.measured, c.rule);
    }
    // Every verdict comes with what was measured, and the table lists every statement.
    assert!(report.claims.iter().all(|c| !c.measured.is_empty() && !c.paper.is_empty()));
    let table = report.markdown();
    assert!(report.claims.iter().all(|c| table.contains(&format!("`{}`", c.id))));
    assert!(table.contains(&format!("25 statements: {} hold", report.count(Verdict::Holds))));
}
