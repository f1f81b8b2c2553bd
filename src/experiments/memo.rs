//! Protocol runs done once per process. Sweeps, confirmations, refinements and figures ask for
//! the same work again and again: a column's warm-up in every chunk of it, its straight baseline
//! in every long-settle check, every refinement round and every figure; the cells a refinement's
//! local grid shares with the last one; the long-settle run of a cell that both an envelope and a
//! maximum check. Each is computed once and kept here, keyed by every bit of its parameters and
//! protocol, so that a result is bit for bit what `protocol::run` gives (tested below and in
//! `sweep::tests`).
//!
//! Three tables, each bounded (a full table is emptied, which changes no result, only what is
//! computed again):
//! - warm-ups, by the parameters without their turning asymmetry, the turn's side and the
//!   protocol's warm-up part (they depend on nothing else; `Protocol::warm_up_part`);
//! - straight walks finished from them, by the same key: a column's intensity-0 cell, and the
//!   baseline of every turn of that side;
//! - every cell's outcome, by its full parameters and protocol.
//!
//! Outcomes from here carry no footfalls (`Outcome::footfalls` is empty): the sweeps read the
//! measures only.

use crate::model::dynamics::Stats;
use crate::model::params::{BendingCom, DisplacementReference, ParamError, Params};
use crate::model::protocol::{self, Baseline, Footfalls, Outcome, Protocol, WarmedUp};
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// Every bit of a run's parameters, its protocol and its turn's side.
type Key = [u64; 21];

fn key(p: &Params, protocol: &Protocol, turn_sign: f64) -> Key {
    let (b, c, v) = (&p.body, &p.controls, &p.variant);
    let reading = |r: DisplacementReference| r as u64;
    let com = |m: BendingCom| m as u64;
    [
        b.length.to_bits(),
        b.height.to_bits(),
        b.half_width.to_bits(),
        b.max_displacement.to_bits(),
        b.mass.to_bits(),
        b.friction.to_bits(),
        b.gravity.to_bits(),
        c.propulsion.to_bits(),
        c.bending.to_bits(),
        c.lateral_force.to_bits(),
        c.lateral_shift.to_bits(),
        c.axial_shift.to_bits(),
        reading(v.displacement_reference),
        v.bending_frame.to_bits(),
        com(v.bending_com),
        p.numerics.dt.to_bits(),
        protocol.warmup.to_bits(),
        protocol.ramp.to_bits(),
        protocol.settle.to_bits(),
        protocol.measure.to_bits(),
        turn_sign.to_bits(),
    ]
}

/// One table: each key's value is computed by the first caller; callers of the same key at the
/// same time wait for it instead of computing it again.
struct Table<V> {
    entries: Mutex<HashMap<Key, Arc<OnceLock<V>>>>,
    capacity: usize,
}

impl<V: Clone> Table<V> {
    fn new(capacity: usize) -> Table<V> {
        Table { entries: Mutex::new(HashMap::new()), capacity }
    }

    fn get_or(&self, key: Key, compute: impl FnOnce() -> V) -> V {
        let slot = {
            // A poisoned lock only means a panic elsewhere; the map itself is always whole.
            let mut map = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            if map.len() >= self.capacity && !map.contains_key(&key) {
                map.clear();
            }
            Arc::clone(map.entry(key).or_default())
        };
        slot.get_or_init(compute).clone()
    }

    fn clear(&self) {
        self.entries.lock().unwrap_or_else(|e| e.into_inner()).clear();
    }
}

/// A straight walk finished from a warm-up: its outcome (the intensity-0 cell), and its
/// verdict as the baseline of turns to its side.
#[derive(Clone)]
struct Straight {
    outcome: Outcome,
    baseline: Baseline,
}

struct Memo {
    warm_ups: Table<Result<WarmedUp, ParamError>>,
    straights: Table<Result<Straight, ParamError>>,
    cells: Table<Result<Outcome, ParamError>>,
    work: Work,
}

/// What the memo was asked for and what it computed, since the process started.
#[derive(Debug, Default)]
struct Work {
    asked: AtomicU64,
    computed: AtomicU64,
    warm_ups: AtomicU64,
    straights: AtomicU64,
    steps: AtomicU64,
}

/// The memo's work so far: outcomes asked for, outcomes, warm-ups and straight walks computed,
/// and the RK4 steps (regular and trial) all of it took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    pub asked: u64,
    pub computed: u64,
    pub warm_ups: u64,
    pub straights: u64,
    pub steps: u64,
}

/// The memo's work since the process started (or the last [`clear`]).
pub fn counts() -> Counts {
    let w = &memo().work;
    let get = |a: &AtomicU64| a.load(Ordering::Relaxed);
    Counts {
        asked: get(&w.asked),
        computed: get(&w.computed),
        warm_ups: get(&w.warm_ups),
        straights: get(&w.straights),
        steps: get(&w.steps),
    }
}

fn add(counter: &AtomicU64, n: u64) {
    counter.fetch_add(n, Ordering::Relaxed);
}

/// RK4 steps taken from `from` to `to`, regular and trial.
fn steps_between(from: Stats, to: Stats) -> u64 {
    (to.steps + to.locate_steps).saturating_sub(from.steps + from.locate_steps)
}

fn memo() -> &'static Memo {
    static MEMO: OnceLock<Memo> = OnceLock::new();
    // About 10 MB of warm-ups and straight walks and 40 MB of cells at most.
    MEMO.get_or_init(|| Memo {
        warm_ups: Table::new(4096),
        straights: Table::new(4096),
        cells: Table::new(1 << 16),
        work: Work::default(),
    })
}

/// Forget everything (benchmarks that time the work itself).
pub fn clear() {
    let m = memo();
    m.warm_ups.clear();
    m.straights.clear();
    m.cells.clear();
    for counter in [&m.work.asked, &m.work.computed, &m.work.warm_ups, &m.work.straights, &m.work.steps] {
        counter.store(0, Ordering::Relaxed);
    }
}

/// The parameters a warm-up and a straight walk depend on: the turning asymmetry exactly zero.
fn without_asymmetry(p: &Params) -> Params {
    let mut q = *p;
    (q.controls.bending, q.controls.lateral_force, q.controls.lateral_shift) = (0.0, 0.0, 0.0);
    q
}

fn warm_up(straight: &Params, protocol: &Protocol, turn_sign: f64) -> Result<WarmedUp, ParamError> {
    // Keyed by the part of the protocol it depends on: the long-settle check of a cell shares
    // the cell's warm-up.
    memo().warm_ups.get_or(key(straight, &protocol.warm_up_part(&straight.body), turn_sign), || {
        let warm = protocol::warm_up_from(straight, turn_sign, protocol, Footfalls::Measured)?;
        add(&memo().work.warm_ups, 1);
        add(&memo().work.steps, steps_between(Stats::default(), warm.stats()));
        Ok(warm)
    })
}

fn straight_walk(straight: &Params, protocol: &Protocol, turn_sign: f64) -> Result<Straight, ParamError> {
    memo().straights.get_or(key(straight, protocol, turn_sign), || {
        let warm = warm_up(straight, protocol, turn_sign)?;
        let from = warm.stats();
        let sim = protocol::simulate(warm, straight, protocol, Footfalls::Measured);
        add(&memo().work.straights, 1);
        add(&memo().work.steps, steps_between(from, sim.stats()));
        let baseline = Baseline::of(&sim, turn_sign, protocol);
        let mut outcome = protocol::outcome(sim, straight, protocol, None);
        outcome.footfalls = Vec::new();
        Ok(Straight { outcome, baseline })
    })
}

/// The outcome of `protocol::run(params, protocol)`, without its footfalls, computed once per
/// process.
pub fn outcome(params: &Params, protocol: &Protocol) -> Result<Outcome, ParamError> {
    let turn_sign = params.controls.turn_sign();
    add(&memo().work.asked, 1);
    memo().cells.get_or(key(params, protocol, turn_sign), || {
        add(&memo().work.computed, 1);
        params.validate()?;
        protocol.validate()?;
        let straight = without_asymmetry(params);
        let walk = straight_walk(&straight, protocol, turn_sign)?;
        if params.controls.is_straight() {
            return Ok(Outcome { params: *params, ..walk.outcome });
        }
        let warm = warm_up(&straight, protocol, turn_sign)?;
        let from = warm.stats();
        let sim = protocol::simulate(warm, params, protocol, Footfalls::Measured);
        add(&memo().work.steps, steps_between(from, sim.stats()));
        let mut outcome = protocol::outcome(sim, params, protocol, Some(walk.baseline));
        outcome.footfalls = Vec::new();
        Ok(outcome)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Controls;

    /// Outcomes compared as the sweeps read them: every measure, no footfalls.
    fn measures(o: &Outcome) -> String {
        serde_json::to_string(o).expect("an outcome serialises")
    }

    #[test]
    fn a_remembered_run_is_the_run_bit_for_bit() {
        let cases = [
            Controls { propulsion: 330.0, lateral_force: 100.0, axial_shift: 1.0, ..Controls::default() },
            Controls { propulsion: 330.0, axial_shift: 1.0, ..Controls::default() },
            Controls { propulsion: 120.0, bending: -0.6, axial_shift: 1.0, ..Controls::default() },
            // Lateral force left against lateral shift right: the left stagger, a -0 shift in
            // the straight walk.
            Controls {
                propulsion: 850.0,
                lateral_force: 45.0,
                lateral_shift: -0.21,
                axial_shift: 0.4,
                ..Controls::default()
            },
            // Falls.
            Controls { propulsion: 100.0, lateral_force: 500.0, ..Controls::default() },
        ];
        for c in cases {
            let p = Params { controls: c, ..Params::default() };
            let proto = Protocol::for_params(&p);
            let alone = protocol::run(&p, &proto).unwrap();
            for _ in 0..2 {
                let kept = outcome(&p, &proto).unwrap();
                assert!(kept.footfalls.is_empty());
                assert_eq!(measures(&kept), measures(&alone), "{c:?}");
            }
            let doubled = proto.scaled_to(2.0 * proto.total()).unwrap();
            assert_eq!(measures(&outcome(&p, &doubled).unwrap()), measures(&protocol::run(&p, &doubled).unwrap()), "{c:?} doubled");
            // The long-settle check starts from the cell's own warm-up, kept once.
            let long = Protocol { settle: 10.0 * proto.settle, ..proto };
            assert_eq!(measures(&outcome(&p, &long).unwrap()), measures(&protocol::run(&p, &long).unwrap()), "{c:?} long settle");
            let (straight, sign) = (without_asymmetry(&p), c.turn_sign());
            let warm_ups = memo().warm_ups.entries.lock().unwrap();
            assert!(warm_ups.contains_key(&key(&straight, &proto.warm_up_part(&p.body), sign)), "{c:?}");
            assert!(!warm_ups.contains_key(&key(&straight, &long, sign)) && !warm_ups.contains_key(&key(&straight, &proto, sign)), "{c:?}");
        }
    }

    #[test]
    fn bad_parameters_are_refused_as_by_a_run() {
        let p = Params { controls: Controls { propulsion: -1.0, ..Controls::default() }, ..Params::default() };
        let proto = Protocol::for_params(&Params::default());
        assert_eq!(outcome(&p, &proto).unwrap_err().to_string(), protocol::run(&p, &proto).unwrap_err().to_string());
    }
}
