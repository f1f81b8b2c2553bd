//! The pilot on its courses, the turning map it reads, schedules and pushes (native).
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use quadturn::model::strategy::Strategy;
use quadturn::steering::configuration::CONFIGURATIONS;
use quadturn::steering::course::CourseSpec;
use quadturn::steering::course_run::{run_course, Ending};
use quadturn::steering::policy::{Policy, PolicyKind, DEFAULT_CRUISE};
use quadturn::steering::schedule::{self, Schedule};
use quadturn::steering::turning_map::{map_row, turning_map, MAP_PROPULSION};
use quadturn::{Controls, Params, Simulation};

fn policy(id: &str) -> Policy {
    Policy::new(PolicyKind::parse(id).unwrap(), DEFAULT_CRUISE, None).unwrap()
}

#[test]
fn shipped_turning_map_is_what_the_model_measures() {
    let map = turning_map();
    assert_eq!(map.propulsion, MAP_PROPULSION.to_vec());
    assert_eq!(map.rows.len(), CONFIGURATIONS.len());
    // Two rows per configuration, measured again: bit for bit the shipped ones.
    for (c, conf) in CONFIGURATIONS.iter().enumerate() {
        for j in [c % 13, 6 + c] {
            let fresh = map_row(&Params::default(), conf, map.propulsion[j], map.steps).unwrap();
            assert_eq!(fresh, map.rows[c][j], "{} at {} dyn: run `quadturn steer-map --out src/steering/turning_map_data.rs`", conf.id, map.propulsion[j]);
        }
    }
}

#[test]
fn turning_map_shows_the_papers_speed_ranking() {
    let map = turning_map();
    let cap = |id: &str, f0: f64| map.capacity(CONFIGURATIONS.iter().position(|c| c.id == id).unwrap(), f0);
    // Below 5 cm/s bending is the one that turns; at 10-15 cm/s lateral force; at 23 cm/s
    // lateral shift reaches about what lateral force does, and bending is behind.
    for f0 in [60.0, 80.0, 110.0] {
        assert!(map.speed(f0) < 5.0);
        assert!(cap("bending", f0) > 0.08 && cap("bending", f0) > 2.0 * cap("lateral-force", f0), "{f0}");
    }
    for f0 in [330.0, 420.0, 520.0] {
        assert!(cap("lateral-force", f0) > 1.3 * cap("bending", f0), "{f0}");
    }
    assert!(cap("lateral-shift", 780.0) > 0.9 * cap("lateral-force", 780.0) && cap("lateral-shift", 780.0) > 1.5 * cap("bending", 780.0));
}

#[test]
fn speed_dependent_and_best_policies_walk_every_course_without_falling() {
    for course in ["corner", "circle:10", "circle:6", "eight"] {
        for id in ["paper", "best"] {
            let (r, traj) = run_course(&Params::default(), CourseSpec::parse(course).unwrap(), policy(id), None).unwrap();
            assert_eq!(r.ending, Ending::Reached, "{course} {id}: {r:?}");
            assert!(!r.fell && !r.left_arena, "{course} {id}");
            assert!(r.path_error_max.unwrap() < 6.5 && r.path_error_rms.unwrap() < 3.0, "{course} {id}: {r:?}");
            assert!(r.time_to_goal.unwrap() > r.path_length / 25.0, "{course} {id}: faster than the fastest walk");
            assert_eq!(traj.last().unwrap().progress, 1.0);
        }
    }
}

#[test]
fn the_pilot_slows_for_the_corner_and_speeds_up_after() {
    let (r, traj) = run_course(&Params::default(), CourseSpec::Corner, policy("paper"), None).unwrap();
    assert!(r.min_propulsion < 0.7 * DEFAULT_CRUISE, "{}", r.min_propulsion);
    let slowest = traj.iter().position(|p| p.controls.propulsion == r.min_propulsion).unwrap();
    assert!(traj[slowest..].iter().any(|p| p.controls.propulsion == DEFAULT_CRUISE), "speeds up again");
    // The paper's policy switches strategy with speed: lateral force in the corner, lateral shift
    // at cruise speed.
    assert!(r.configuration_time.contains_key("lateral-force") && r.configuration_time.contains_key("lateral-shift"), "{:?}", r.configuration_time);
    // Without speed adaptation at cruise speed, bending alone cannot follow the course.
    let fixed = Policy::new(PolicyKind::Fixed(Strategy::Bending), DEFAULT_CRUISE, None).unwrap();
    assert!(!fixed.adapt_speed);
    let (b, _) = run_course(&Params::default(), CourseSpec::Circle { radius: 10.0 }, fixed, None).unwrap();
    assert_ne!(b.ending, Ending::Reached, "{b:?}");
    assert!(b.path_error_max.unwrap() > 20.0);
}

#[test]
fn point_goals_in_every_direction_are_reached() {
    for (x, y) in [(30.0, 0.0), (20.0, 30.0), (10.0, -20.0), (-20.0, 10.0)] {
        let (r, _) = run_course(&Params::default(), CourseSpec::Point { x, y }, policy("best"), None).unwrap();
        assert_eq!(r.ending, Ending::Reached, "({x}, {y}): {r:?}");
        assert!(r.path_error_rms.is_none());
    }
}

#[test]
fn bad_steering_input_is_an_error_not_a_panic() {
    let e = run_course(&Params::default(), CourseSpec::Circle { radius: 0.5 }, policy("paper"), None).unwrap_err();
    assert_eq!(e.to_string(), "invalid radius = 0.5: valid range is [2, 100] cm");
    let e = run_course(&Params::default(), CourseSpec::Corner, policy("paper"), Some(f64::NAN)).unwrap_err();
    assert!(e.to_string().starts_with("invalid max-time = NaN"));
    assert!(Policy::new(PolicyKind::Best, f64::INFINITY, None).is_err());
}

#[test]
fn sequenced_commands_change_the_turn_when_they_apply() {
    let params = Params { controls: schedule::example_start("zigzag"), ..Params::default() };
    let (_, _, _, json) = schedule::examples().into_iter().find(|e| e.0 == "zigzag").unwrap();
    let s = Schedule::from_json(json, &params.body).unwrap();
    let (r, traj) = schedule::run(&params, &s, 19.5).unwrap();
    assert!(!r.fell);
    let at: Vec<f64> = r.applied.iter().map(|a| a.applied_at).collect();
    for (a, want) in at.iter().zip([2.0, 6.0, 10.0, 14.0]) {
        assert!((a - want).abs() < 1e-9, "{at:?}");
    }
    // Straight, left, right, left, straight: the segments' curvature follows the commands.
    let k: Vec<f64> = r.segments.iter().map(|g| g.curvature.unwrap()).collect();
    assert!(k[0].abs() < 0.01 && k[1] > 0.05 && k[2] < -0.05 && k[3] > 0.05 && k[4].abs() < 0.03, "{k:?}");
    // Between its applications the lateral force ramps as scheduled, never beyond its values.
    assert!(traj.iter().all(|p| p.controls.lateral_force.abs() <= 150.0));
    let t3 = traj.iter().find(|p| p.t > 6.5 - 1e-9).unwrap();
    // Half a second into the 1-s reversal from +150 to -150 dyn: half way, about 0.
    assert!((t3.controls.lateral_force - 150.0 * (1.0 - 2.0 * 0.5)).abs() < 15.0, "{}", t3.controls.lateral_force);
}

#[test]
fn every_example_schedule_runs_without_a_fall() {
    for (id, _, _, json) in schedule::examples() {
        let params = Params { controls: schedule::example_start(id), ..Params::default() };
        let s = Schedule::from_json(json, &params.body).unwrap();
        let (r, _) = schedule::run(&params, &s, s.default_duration(&params)).unwrap();
        assert!(!r.fell, "{id}: {:?}", r.failure);
        assert!(r.not_applied.is_empty(), "{id}: {:?}", r.not_applied);
    }
}

#[test]
fn a_push_changes_the_velocity_by_impulse_over_mass_and_a_hard_one_fells() {
    let p = Params {
        controls: Controls { propulsion: 330.0, axial_shift: 1.0, ..Controls::default() },
        ..Params::default()
    };
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance(3.0);
    let v0 = sim.state().vel;
    sim.push(DVec2::new(0.0, 50.0)).unwrap();
    assert!((sim.state().vel - v0 - DVec2::new(0.0, 2.0)).length() < 1e-12);
    let mut soft = sim.clone();
    soft.advance(5.0);
    assert!(soft.failure().is_none(), "a 2 cm/s nudge is absorbed");
    sim.push(DVec2::new(0.0, 1000.0)).unwrap();
    sim.advance(5.0);
    assert!(sim.failure().is_some(), "a 40 cm/s shove sideways fells the model");
    let mut s2 = Simulation::new(&p).unwrap();
    assert_eq!(s2.push(DVec2::new(f64::NAN, 0.0)).unwrap_err().to_string(), "invalid impulse x = NaN: valid range is [-1000, 1000] g cm/s");
    assert!(s2.push(DVec2::new(800.0, 800.0)).unwrap_err().to_string().starts_with("invalid impulse = 1131"));
}

#[test]
fn at_low_cruise_speed_the_papers_policy_bends_and_the_best_adds_lateral_force() {
    // About 6 cm/s on a 6-cm circle (0.17 /cm, twice that with the pilot's headroom): no single
    // strategy covers it at the cruise speed, so the paper's policy slows to where bending turns
    // sharpest (docs/STEERING.md); the best policy turns it with bending plus lateral force, the
    // pair that beats either alone at low speed (Fig. 9A). Both walk the course.
    let at = |id: &str| Policy::new(PolicyKind::parse(id).unwrap(), 200.0, None).unwrap();
    let (best, _) = run_course(&Params::default(), CourseSpec::Circle { radius: 6.0 }, at("best"), None).unwrap();
    let (paper, _) = run_course(&Params::default(), CourseSpec::Circle { radius: 6.0 }, at("paper"), None).unwrap();
    assert_eq!((best.ending, paper.ending), (Ending::Reached, Ending::Reached));
    assert!(paper.configuration_time.keys().all(|k| k == "bending") && paper.min_propulsion < 200.0, "{paper:?}");
    assert!(best.configuration_time.contains_key("bending+lateral-force"), "{best:?}");
    // Bending alone turns at 0.13 /cm at most, so the paper's policy walks wide of the circle;
    // the pair keeps to it.
    let (wide, close) = (paper.path_error_max.unwrap(), best.path_error_max.unwrap());
    assert!(close < 4.0 && wide > 1.5 * close, "paper {wide} cm, best {close} cm off the course");
}
