//! The exported wasm API, under Node (`wasm-pack test --node`).
#![cfg(target_arch = "wasm32")]

mod common;
use common::PINNED_KEYS;
use quadturn::wasm::{bodies, check_control, control_table, frame_layout, panel_column, panel_plan, parse_control, presets, run_protocol, Simulation};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = js_sys::Object::new();
    for (k, v) in pairs {
        js_sys::Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn num(pairs: &[(&str, f64)]) -> JsValue {
    obj(&pairs.iter().map(|(k, v)| (*k, JsValue::from_f64(*v))).collect::<Vec<_>>())
}

fn message(e: JsError) -> String {
    js_sys::Error::from(JsValue::from(e)).message().into()
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn frame(sim: &mut Simulation) -> Vec<f64> {
    let ptr = sim.frame_ptr();
    // SAFETY: the pointer and length describe the simulation's own frame buffer, alive here.
    unsafe { std::slice::from_raw_parts(ptr, sim.frame_len()) }.to_vec()
}

#[wasm_bindgen_test]
fn builds_steps_and_exposes_its_frame() {
    let mut sim = Simulation::new(num(&[("propulsion", 330.0), ("axial-shift", 1.0)])).unwrap();
    let layout = frame_layout().unwrap();
    let at = |k: &str| get(&layout, k).as_f64().unwrap() as usize;
    assert_eq!(sim.frame_len(), at("length"));
    sim.advance(1.0).unwrap();
    assert!((sim.time() - 1.0).abs() < 1e-9);
    let f = frame(&mut sim);
    assert!(f.iter().all(|x| x.is_finite()));
    assert!(f[at("x")] > 5.0, "walked forward: {}", f[at("x")]);
    let stance = f[at("stanceCount")];
    assert!((2.0..=4.0).contains(&stance));
    let t = sim.time();
    sim.step();
    assert!((sim.time() - t - sim.dt()).abs() < 1e-12);
}

#[wasm_bindgen_test]
fn steering_while_running_turns_the_model() {
    let mut sim = Simulation::new(num(&[("propulsion", 330.0), ("axial-shift", 1.0)])).unwrap();
    sim.set_control("lateral-force", JsValue::from(150.0)).unwrap();
    for _ in 0..20 {
        sim.advance(1.0).unwrap();
    }
    let r = sim.readout().unwrap();
    assert!(get(&r, "curvature").as_f64().unwrap() > 0.05);
    assert_eq!(get(&r, "stage").as_string().unwrap(), "steering");
    sim.set_control("lateral-force", JsValue::from(-150.0)).unwrap();
    for _ in 0..20 {
        sim.advance(1.0).unwrap();
    }
    assert!(get(&sim.readout().unwrap(), "curvature").as_f64().unwrap() < -0.05);
    assert!(!sim.failed());
    let footfalls: js_sys::Array = sim.footfalls(0).unwrap().into();
    assert!(footfalls.length() > 100);
}

#[wasm_bindgen_test]
fn bad_input_is_an_error_naming_parameter_value_and_range() {
    let e = |r: Result<Simulation, JsError>| message(r.err().expect("an error"));
    assert_eq!(e(Simulation::new(num(&[("propulsion", -5.0)]))), "invalid propulsion = -5: valid range is [10, 2000] dyn");
    assert!(e(Simulation::new(num(&[("wobble", 1.0)]))).starts_with("unknown parameter 'wobble'"));
    assert!(e(Simulation::new(obj(&[("bending", JsValue::from_str("abc"))]))).contains("invalid bending = 'abc': valid range is a number in [-2, 2] rad"));
    assert!(e(Simulation::new(num(&[("lateral-shift", 1.0)]))).starts_with("invalid lateral-shift = 1"));
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    assert_eq!(message(sim.set_control("bending", JsValue::from(3.0)).unwrap_err()), "invalid bending = 3: valid range is [-2, 2] rad");
    assert!(message(sim.set_control("wobble", JsValue::from(1.0)).unwrap_err()).starts_with("unknown control 'wobble'"));
    assert_eq!(message(sim.advance(-1.0).unwrap_err()), "invalid seconds = -1: valid range is [0, 1] s");
    assert!(message(sim.advance(f64::NAN).unwrap_err()).contains("seconds = NaN"));
    assert!(message(check_control("axial-shift", 5.0).unwrap_err()).contains("axial-shift = 5"));
    assert!(check_control("axial-shift", 1.0).is_ok());
    // Nothing was applied by the failed calls.
    assert_eq!(sim.time(), 0.0);
}

#[wasm_bindgen_test]
fn reset_starts_again_with_the_current_targets() {
    let mut sim = Simulation::new(num(&[("propulsion", 330.0)])).unwrap();
    sim.set_control("bending", JsValue::from(0.2)).unwrap();
    sim.advance(0.5).unwrap();
    sim.reset().unwrap();
    assert_eq!(sim.time(), 0.0);
    let p = sim.params().unwrap();
    assert_eq!(get(&get(&p, "controls"), "bending").as_f64(), Some(0.2));
    assert_eq!(sim.trace_count(), 0);
}

#[wasm_bindgen_test]
fn tables_and_presets_come_from_the_model() {
    let rows: js_sys::Array = control_table().unwrap().into();
    assert_eq!(rows.length(), 5);
    assert_eq!(get(&rows.get(0), "name").as_string().unwrap(), "propulsion");
    assert_eq!(get(&rows.get(0), "unit").as_string().unwrap(), "dyn");
    let list: js_sys::Array = presets().unwrap().into();
    assert_eq!(list.length(), 5);
    // Every preset is valid input.
    for p in list.iter() {
        let c = get(&p, "controls");
        let mut sim = Simulation::new(obj(&[("controls", c)])).unwrap();
        sim.advance(0.2).unwrap();
    }
}

#[wasm_bindgen_test]
fn the_standard_run_equals_the_native_one() {
    let fixture: serde_json::Value = serde_json::from_str(include_str!("fixtures/standard_run.json")).unwrap();
    let o = run_protocol(num(&[("propulsion", 330.0), ("lateral-force", 100.0), ("axial-shift", 1.0)]), None).unwrap();
    let o: serde_json::Value = serde_wasm_bindgen::from_value(o).unwrap();
    // Through text, as the fixture was (tests/numerics.rs says why).
    let o: serde_json::Value = serde_json::from_str(&o.to_string()).unwrap();
    // The CLI's JSON (the fixture) in snake_case; the JS API's names are camelCase.
    for key in PINNED_KEYS {
        let js = camel(key);
        assert!(same(&o[&js], &camel_keys(&fixture[key])), "{js}: {} against {}", o[&js], fixture[key]);
    }
}

/// snake_case to camelCase, as the JS API names fields.
fn camel(key: &str) -> String {
    let mut out = String::new();
    let mut up = false;
    for ch in key.chars() {
        if ch == '_' {
            up = true;
        } else if up {
            out.extend(ch.to_uppercase());
            up = false;
        } else {
            out.push(ch);
        }
    }
    out
}

/// A CLI JSON value with its object keys in camelCase.
fn camel_keys(v: &serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Object(m) => Value::Object(m.iter().map(|(k, v)| (camel(k), camel_keys(v))).collect()),
        Value::Array(a) => Value::Array(a.iter().map(camel_keys).collect()),
        _ => v.clone(),
    }
}

/// Equal JSON, numbers compared as f64: a JS number that is a whole number comes back from
/// wasm as an integer (0), where the native JSON writes the float (0.0).
fn same(a: &serde_json::Value, b: &serde_json::Value) -> bool {
    use serde_json::Value;
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => x.as_f64() == y.as_f64(),
        (Value::Object(x), Value::Object(y)) => x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same(v, w))),
        (Value::Array(x), Value::Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(v, w)| same(v, w)),
        _ => a == b,
    }
}

fn status(v: &JsValue, key: &str) -> JsValue {
    assert!(!v.is_null(), "no status");
    get(v, key)
}

#[wasm_bindgen_test]
fn the_pilot_walks_the_corner_and_tags_the_trace() {
    let mut sim = Simulation::new(num(&[("propulsion", 700.0), ("axial-shift", 1.0)])).unwrap();
    sim.advance(1.0).unwrap();
    let goal = obj(&[("course", JsValue::from_str("corner")), ("policy", JsValue::from_str("paper"))]);
    sim.set_goal(goal).unwrap();
    assert_eq!(get(&sim.readout().unwrap(), "mode").as_string().unwrap(), "goal");
    let path = sim.course_path().unwrap();
    assert_eq!(js_sys::Array::from(&get(&path, "arena")).length(), 4);
    let mut k = 0;
    while !status(&sim.steer_status().unwrap(), "finished").as_bool().unwrap() && k < 300 {
        sim.advance(0.1).unwrap();
        k += 1;
    }
    let s = sim.steer_status().unwrap();
    assert!(status(&s, "reached").as_bool().unwrap(), "{:?}", s);
    assert!(!status(&s, "fell").as_bool().unwrap());
    assert!(status(&s, "timeToGoal").as_f64().unwrap() > 2.0);
    // SAFETY: the tag ring is the simulation's own buffer of tracePoints bytes, alive here.
    let tags = unsafe { std::slice::from_raw_parts(sim.trace_tag_ptr(), sim.trace_count()) };
    assert!(tags.contains(&2), "lateral force (tag 2) used in the corner: {:?}", &tags[..tags.len().min(40)]);
    sim.clear_goal();
    assert_eq!(get(&sim.readout().unwrap(), "mode").as_string().unwrap(), "manual");
    assert!(sim.steer_status().unwrap().is_null());
    // Bad goals name the field.
    let bad = obj(&[("course", JsValue::from_str("circle")), ("radius", JsValue::from_f64(1.0))]);
    assert_eq!(message(sim.set_goal(bad).unwrap_err()), "invalid radius = 1: valid range is [2, 100] cm");
    let bad = obj(&[("course", JsValue::from_str("corner")), ("policy", JsValue::from_str("fast"))]);
    assert!(message(sim.set_goal(bad).unwrap_err()).starts_with("invalid policy = 'fast'"));
    let bad = obj(&[("course", JsValue::from_str("point")), ("x", JsValue::from_f64(3.0))]);
    assert!(message(sim.set_goal(bad).unwrap_err()).starts_with("missing y"));
}

#[wasm_bindgen_test]
fn a_fork_runs_on_from_the_same_state() {
    let mut a = Simulation::new(num(&[("propulsion", 330.0), ("axial-shift", 1.0), ("bending", 0.3)])).unwrap();
    a.advance(1.0).unwrap();
    a.advance(1.0).unwrap();
    let mut b = a.fork();
    a.advance(1.0).unwrap();
    b.advance(1.0).unwrap();
    assert_eq!(frame(&mut a), frame(&mut b));
    b.set_control("bending", JsValue::from(0.0)).unwrap();
    a.advance(1.0).unwrap();
    b.advance(1.0).unwrap();
    assert_ne!(frame(&mut a), frame(&mut b));
}

#[wasm_bindgen_test]
fn pushes_and_schedules_from_js() {
    let mut sim = Simulation::new(num(&[("propulsion", 330.0), ("axial-shift", 1.0)])).unwrap();
    sim.advance(1.0).unwrap();
    assert!(message(sim.push(f64::NAN, 0.0).unwrap_err()).starts_with("invalid impulse x = NaN"));
    assert!(message(sim.push(2000.0, 0.0).unwrap_err()).starts_with("invalid impulse = 2000"));
    sim.push(0.0, 1000.0).unwrap();
    sim.advance(1.0).unwrap();
    assert!(sim.failed(), "a 40 cm/s shove sideways fells it");

    let mut sim = Simulation::new(num(&[("propulsion", 330.0), ("axial-shift", 1.0)])).unwrap();
    let bad: JsValue = js_sys::JSON::parse(r#"{"steps": [{"t": 1, "set": {"lateral-force": 900}}]}"#).unwrap();
    assert_eq!(message(sim.set_schedule(bad).unwrap_err()), "steps[0].set.lateral-force: invalid lateral-force = 900: valid range is [-500, 500] dyn");
    let s: JsValue = js_sys::JSON::parse(r#"{"steps": [{"t": 0.505, "set": {"lateral-force": 100}}]}"#).unwrap();
    sim.set_schedule(s).unwrap();
    sim.advance(1.0).unwrap();
    let st = sim.schedule_status().unwrap();
    let applied = js_sys::Array::from(&get(&st, "applied"));
    assert_eq!(applied.length(), 1);
    assert!((get(&applied.get(0), "at").as_f64().unwrap() - 0.505).abs() < 1e-9);
    assert!(get(&st, "done").as_bool().unwrap());
    assert_eq!(get(&get(&sim.readout().unwrap(), "applied"), "lateral-force").as_f64().unwrap(), 100.0);
}

fn keys(v: &JsValue) -> Vec<String> {
    js_sys::Object::keys(v.unchecked_ref::<js_sys::Object>()).iter().map(|k| k.as_string().unwrap()).collect()
}

/// Every key of every object in `v`, with its path.
fn all_keys(v: &JsValue, path: &str, out: &mut Vec<String>) {
    if js_sys::Array::is_array(v) {
        for (i, x) in js_sys::Array::from(v).iter().enumerate() {
            all_keys(&x, &format!("{path}[{i}]"), out);
        }
    } else if v.is_object() {
        for k in keys(v) {
            all_keys(&get(v, &k), &format!("{path}.{k}"), out);
            out.push(format!("{path}.{k}"));
        }
    }
}

#[wasm_bindgen_test]
fn every_key_is_camel_case_and_controls_have_the_table_names() {
    let mut sim = Simulation::new(num(&[("propulsion", 330.0), ("lateral-force", 100.0), ("axial-shift", 1.0)])).unwrap();
    sim.advance(1.0).unwrap();
    let names: Vec<String> = js_sys::Array::from(&control_table().unwrap()).iter().map(|r| get(&r, "name").as_string().unwrap()).collect();
    let r = sim.readout().unwrap();
    assert_eq!(keys(&get(&r, "target")), names, "a control object is keyed by the table's names, in its order");
    assert_eq!(keys(&get(&sim.params().unwrap(), "controls")), names);
    assert_eq!(get(&get(&sim.params().unwrap(), "body"), "halfWidth").as_f64(), Some(1.0));
    let o = run_protocol(num(&[("propulsion", 330.0), ("lateral-force", 100.0)]), Some(3.0)).unwrap();
    let mut seen = Vec::new();
    for (what, v) in [("readout", r), ("outcome", o), ("footfalls", sim.footfalls(0).unwrap()), ("params", sim.params().unwrap())] {
        all_keys(&v, what, &mut seen);
    }
    let control_keys = ["lateral-force", "lateral-shift", "axial-shift"];
    let bad: Vec<&String> = seen
        .iter()
        .filter(|k| {
            let last = k.rsplit('.').next().unwrap();
            last.contains('_') || (last.contains('-') && !control_keys.contains(&last))
        })
        .collect();
    assert!(bad.is_empty(), "keys not in the JS API's style: {bad:?}");
    for k in [
        "outcome.failureDetail",
        "outcome.straightSpeed",
        "outcome.dutyFactors.LF",
        "outcome.params.variant.bendingFrame",
        "readout.strideFrequency",
        "readout.dutyRatioFore",
    ] {
        assert!(seen.iter().any(|s| s == k), "{k} in {seen:?}");
    }
}

#[wasm_bindgen_test]
fn params_go_out_and_come_back_with_the_same_names() {
    let mut a = Simulation::new(num(&[("propulsion", 500.0), ("bending", 0.3), ("half-width", 1.2)])).unwrap();
    a.set_control("lateral-shift", JsValue::from(0.2)).unwrap();
    let p = a.params().unwrap();
    let b = Simulation::new(p.clone()).unwrap();
    assert_eq!(
        serde_wasm_bindgen::from_value::<serde_json::Value>(b.params().unwrap()).unwrap(),
        serde_wasm_bindgen::from_value::<serde_json::Value>(p).unwrap()
    );
    let nested = js_sys::JSON::parse(r#"{"body": {"maxDisplacement": 6}, "controls": {"lateral-force": 50}, "variant": {"bendingFrame": "body"}}"#).unwrap();
    let p = Simulation::new(nested).unwrap().params().unwrap();
    assert_eq!(get(&get(&p, "body"), "maxDisplacement").as_f64(), Some(6.0));
    assert_eq!(get(&get(&p, "controls"), "lateral-force").as_f64(), Some(50.0));
    assert_eq!(get(&get(&p, "variant"), "bendingFrame").as_f64(), Some(0.0));
    let e = |json: &str| message(Simulation::new(js_sys::JSON::parse(json).unwrap()).err().expect("an error"));
    assert_eq!(
        e(r#"{"body": {"half_width": 1}}"#),
        "unknown field 'half_width' in body: valid fields are length, height, halfWidth, maxDisplacement, mass, friction, gravity"
    );
    assert_eq!(
        e(r#"{"controls": {"lateral_force": 1}}"#),
        "unknown field 'lateral_force' in controls: valid fields are propulsion, bending, lateral-force, lateral-shift, axial-shift"
    );
    assert_eq!(e(r#"{"body": {"mass": "heavy"}}"#), "invalid body.mass = 'heavy': valid range is a number in [5, 5000] g");
    assert_eq!(e(r#"{"body": 3}"#), "invalid body = 3: valid range is an object with length, height, halfWidth, maxDisplacement, mass, friction, gravity");
    assert_eq!(e(r#"{"controls": {"bending": 9}}"#), "invalid bending = 9: valid range is [-2, 2] rad");
    let m = e(r#"{"variant": {"bendingFrame": "sideways"}}"#);
    assert!(m.starts_with("invalid parameters: ") && m.contains("sideways") && m.contains("a share from 0 (body) to 1 (segment)"), "{m}");
    assert!(e(r#"{"lateral_force": 1}"#).starts_with("unknown parameter 'lateral_force': valid names are propulsion, bending, lateral-force"));
}

#[wasm_bindgen_test]
fn set_control_takes_numbers_only_and_names_text_as_given() {
    let mut sim = Simulation::new(JsValue::UNDEFINED).unwrap();
    assert_eq!(message(sim.set_control("bending", JsValue::from_str("0.3")).unwrap_err()), "invalid bending = '0.3': valid range is a number in [-2, 2] rad");
    assert_eq!(message(sim.set_control("bending", JsValue::from_str("abc")).unwrap_err()), "invalid bending = 'abc': valid range is a number in [-2, 2] rad");
    assert_eq!(message(sim.set_control("bending", JsValue::from_f64(f64::NAN)).unwrap_err()), "invalid bending = NaN: valid range is [-2, 2] rad");
    assert_eq!(message(sim.set_control("bending", JsValue::TRUE).unwrap_err()), "invalid bending = true: valid range is a number in [-2, 2] rad");
    sim.set_control("bending", JsValue::from(0.3)).unwrap();
}

#[wasm_bindgen_test]
fn set_controls_sets_the_given_ones_and_checks_them_together() {
    let mut sim = Simulation::new(num(&[("propulsion", 500.0), ("axial-shift", 1.0)])).unwrap();
    sim.set_controls(num(&[("bending", 0.2), ("lateral-force", 30.0)])).unwrap();
    let t = get(&sim.readout().unwrap(), "target");
    assert_eq!(get(&t, "propulsion").as_f64(), Some(500.0), "the others keep their targets");
    assert_eq!(get(&t, "axial-shift").as_f64(), Some(1.0));
    assert_eq!(get(&t, "bending").as_f64(), Some(0.2));
    assert_eq!(message(sim.set_controls(num(&[("bending", 0.0), ("propulsion", 5.0)])).unwrap_err()), "invalid propulsion = 5: valid range is [10, 2000] dyn");
    assert_eq!(get(&get(&sim.readout().unwrap(), "target"), "bending").as_f64(), Some(0.2), "nothing set on an error");
    assert!(message(sim.set_controls(num(&[("mass", 20.0)])).unwrap_err()).starts_with("unknown control 'mass'"));
    assert!(message(sim.set_controls(JsValue::from_f64(1.0)).unwrap_err()).starts_with("invalid controls"));
}

#[wasm_bindgen_test]
fn parse_control_reads_text_as_typed_and_never_clamps() {
    assert_eq!(parse_control("bending", " 0.4 ").unwrap(), 0.4);
    assert_eq!(parse_control("lateral-force", "-1.5e2").unwrap(), -150.0);
    assert_eq!(parse_control("axial-shift", ".5").unwrap(), 0.5);
    assert_eq!(message(parse_control("bending", "3").unwrap_err()), "invalid bending = 3: valid range is [-2, 2] rad");
    for bad in ["abc", "", "0x10", "1,5", "Infinity", "1e", "--1", "."] {
        assert_eq!(
            message(parse_control("bending", bad).unwrap_err()),
            format!("invalid bending = '{bad}': valid range is a number in [-2, 2] rad"),
            "{bad:?}"
        );
    }
    assert!(message(parse_control("wings", "1").unwrap_err()).starts_with("unknown control 'wings'"));
}

#[wasm_bindgen_test]
fn the_figure_screen_bodies_are_table_1_scaled_and_a_panel_runs_on_them() {
    use quadturn::experiments::panels::{PROPULSION, SPEED_PER_DYN};
    use quadturn::model::params::Params;
    let list: js_sys::Array = bodies().unwrap().into();
    let masses: Vec<f64> = list.iter().map(|b| get(&b, "mass").as_f64().unwrap()).collect();
    assert_eq!(masses, vec![10.0, 25.0, 300.0, 1000.0, 4000.0]);
    // The mouse of the list is Table 1's body exactly.
    let mouse = list.iter().find(|b| get(b, "id").as_string().as_deref() == Some("mouse")).unwrap();
    let body = get(&mouse, "body");
    let t = Params::default().body;
    assert_eq!(
        (get(&body, "length").as_f64(), get(&body, "halfWidth").as_f64(), get(&body, "friction").as_f64()),
        (Some(t.length), Some(t.half_width), Some(t.friction))
    );

    // Without a mass, Table 1's panel; with 4000 g, the same panel in the cat's units.
    let request = |mass: Option<JsValue>, axial: f64| {
        let mut pairs = vec![("kind", JsValue::from_str("lateral-force")), ("n", JsValue::from_f64(3.0)), ("axialShift", JsValue::from_f64(axial))];
        if let Some(m) = mass {
            pairs.push(("mass", m));
        }
        obj(&pairs)
    };
    let f64s = |v: JsValue| -> Vec<f64> { js_sys::Array::from(&v).iter().map(|x| x.as_f64().unwrap()).collect() };
    let plan = panel_plan(request(None, 1.0)).unwrap();
    assert_eq!(f64s(get(&plan, "propulsion")), vec![PROPULSION.0, (PROPULSION.0 + PROPULSION.1) / 2.0, PROPULSION.1]);
    assert_eq!(get(&get(&plan, "maxima"), "lateral-force").as_f64(), Some(500.0));
    assert_eq!(get(&plan, "speedPerDyn").as_f64(), Some(SPEED_PER_DYN));
    let cat = panel_plan(request(Some(JsValue::from_f64(4000.0)), 3.0)).unwrap();
    let weights = 4000.0 / 25.0;
    let p = f64s(get(&cat, "propulsion"));
    assert!((p[0] / PROPULSION.0 - weights).abs() < 1e-9 && (p[2] / PROPULSION.1 - weights).abs() < 1e-9, "{p:?}");
    assert!((get(&get(&cat, "maxima"), "lateral-force").as_f64().unwrap() / 500.0 - weights).abs() < 1e-9);
    assert_eq!(get(&get(&cat, "body"), "mass").as_f64(), Some(4000.0));
    assert!(get(&cat, "speedPerDyn").as_f64().unwrap() < SPEED_PER_DYN);
    // A column of the cat's panel computes (its step is the cat's).
    let column: js_sys::Array = panel_column(request(Some(JsValue::from_f64(4000.0)), 3.0), 1).unwrap().into();
    assert_eq!(column.length(), 3);
    assert!(column.iter().all(|r| get(&r, "curvature").as_f64().is_none_or(|k| k.is_finite())));

    // Bad masses and shifts: errors that name them.
    let e = |r: Result<JsValue, JsError>| message(r.expect_err("an error"));
    assert_eq!(e(panel_plan(request(Some(JsValue::from_f64(5.0)), 1.0))), "invalid mass = 5: valid range is [10, 4000] g");
    assert!(e(panel_plan(request(Some(JsValue::from_str("cat")), 1.0))).starts_with("invalid mass = 'cat': valid range is a number in [10, 4000] g"));
    assert!(e(panel_plan(request(Some(JsValue::from_f64(4000.0)), 9.0))).starts_with("invalid axial-shift = 9: valid range is [0, 7.1"));
}

fn text(v: &JsValue, key: &str) -> String {
    get(v, key).as_string().unwrap_or_default()
}

fn touchdowns(sim: &Simulation, limb: &str) -> usize {
    js_sys::Array::from(&sim.footfalls(0).unwrap()).iter().filter(|e| get(e, "touchdown").as_bool() == Some(true) && text(e, "limb") == limb).count()
}

#[wasm_bindgen_test]
fn the_readout_judges_the_gait_by_the_figures_rule_from_a_settled_start() {
    let slow = num(&[("propulsion", 100.0), ("bending", 0.5), ("axial-shift", 1.0)]);
    let mut sim = Simulation::new(slow.clone()).unwrap();
    assert_eq!(text(&sim.readout().unwrap(), "state"), "starting");
    // The start run off-screen: a steady turn at once, with the figures' curvature.
    sim.settle(None).unwrap();
    let r = sim.readout().unwrap();
    assert_eq!(text(&r, "state"), "turning", "{:?}", js_sys::JSON::stringify(&r));
    let k = get(&r, "curvature").as_f64().unwrap();
    let figure = get(&run_protocol(slow, None).unwrap(), "curvature").as_f64().unwrap();
    assert!((k - figure).abs() < 0.01 * figure, "{k} live, {figure} in the figures");
    assert!((get(&r, "radius").as_f64().unwrap() - 1.0 / k).abs() < 1e-12);
    assert_eq!(get(&r, "strides").as_f64(), get(&r, "stridesNeeded").as_f64());
    // A settled start to at least a given time.
    let mut later = sim.fork();
    later.settle(Some(60.0)).unwrap();
    assert!(later.time() > 60.0 - 1e-6 && later.time() < 60.02, "{}", later.time());
    assert!(later.settle(Some(-1.0)).is_err());
    // One stride per advanceStride: to the next LF touchdown.
    let n = touchdowns(&sim, "LF");
    let s = sim.advance_stride();
    assert!(s > 0.5 && s < 2.0 && touchdowns(&sim, "LF") == n + 1, "{s} s");
    // A control that moves: settling again, and no curvature until judged.
    sim.set_control("bending", JsValue::from(0.3)).unwrap();
    sim.advance(1.0).unwrap();
    let r = sim.readout().unwrap();
    assert_eq!((text(&r, "state"), get(&r, "curvature").is_null()), ("settling".into(), true));
    assert!(get(&r, "strides").as_f64().unwrap() < get(&r, "stridesNeeded").as_f64().unwrap());
    // So does a push.
    let mut pushed = later.fork();
    assert_eq!(text(&pushed.readout().unwrap(), "state"), "turning");
    pushed.push(0.0, 20.0).unwrap();
    assert_eq!(text(&pushed.readout().unwrap(), "state"), "settling");
}

#[wasm_bindgen_test]
fn a_spin_on_the_spot_is_never_read_as_a_turn_and_a_fall_measures_nothing() {
    // 500 dyn of lateral force at 100 dyn, from the page's start: it spins on a 1-cm circle.
    let mut spin = Simulation::new(num(&[("propulsion", 100.0), ("lateral-force", 500.0), ("axial-shift", 1.0)])).unwrap();
    for _ in 0..70 {
        spin.advance(1.0).unwrap();
        let r = spin.readout().unwrap();
        assert!(text(&r, "state") != "turning" && get(&r, "curvature").is_null(), "{:?}", js_sys::JSON::stringify(&r));
    }
    let r = spin.readout().unwrap();
    assert_eq!((text(&r, "state"), text(&r, "unsteady")), ("not_steady".into(), "spinning".into()));
    // 1.5 rad of bending at 330 dyn tips over: after it, no measure.
    let mut fall = Simulation::new(num(&[("propulsion", 330.0), ("bending", 1.5), ("axial-shift", 1.0)])).unwrap();
    fall.settle(None).unwrap();
    let r = fall.readout().unwrap();
    assert_eq!(text(&r, "state"), "fallen");
    for key in ["speed", "curvature", "radius", "strideFrequency"] {
        assert!(get(&r, key).is_null(), "{key} after a fall");
    }
    assert!(!get(&r, "failure").is_null());
}

#[wasm_bindgen_test]
fn a_run_in_whole_ticks_is_the_same_however_its_time_is_split() {
    // A trial run off-screen (1-s calls) is the run the page's frames then show (0.03 s, 0.4 s).
    let c = num(&[("propulsion", 330.0), ("bending", 0.25), ("axial-shift", 1.0)]);
    let run = |chunks: &[f64]| {
        let mut sim = Simulation::new(c.clone()).unwrap();
        for &s in chunks.iter().cycle().take(2000) {
            if sim.time() >= 6.0 - 1e-9 {
                break;
            }
            sim.advance(s).unwrap();
        }
        (sim.time(), frame(&mut sim))
    };
    let (t1, a) = run(&[1.0]);
    assert!((t1 - 6.0).abs() < 1e-9, "{t1}");
    assert_eq!(run(&[0.5]), (t1, a.clone()), "1-s and 0.5-s calls");
    assert_eq!(run(&[0.03, 0.4, 0.07, 0.5]), (t1, a), "1-s calls and a page's frames");
}
