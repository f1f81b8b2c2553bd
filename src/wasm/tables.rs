//! The tables the page builds its controls from: the parameter table, presets, the frame
//! layout, strategies, courses, policies, configurations and example schedules.

use super::convert::{control_spec, decimal, js_err, to_js};
use super::frame::{offsets, TRACE_POINTS};
use crate::experiments::presets::PRESETS;
use crate::experiments::scaling;
use crate::model::dynamics::MAX_PUSH;
use crate::model::params::{Body, Controls, Group, ParamError, Params, TABLE};
use crate::model::strategy::Strategy;
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::course::DEFAULT_RADIUS;
use crate::steering::policy::PolicyKind;
use crate::steering::schedule;
use serde::Serialize;
use std::collections::BTreeMap;
use wasm_bindgen::prelude::*;

/// The parameter table: name, symbol, unit, default, range, step, group and doc of every
/// parameter (controls, body, numerics). Names, units and ranges everywhere come from it.
#[wasm_bindgen(js_name = parameterTable, unchecked_return_type = "ParamRow[]")]
pub fn parameter_table() -> Result<JsValue, JsError> {
    to_js(&TABLE)
}

/// The controls' rows of the parameter table, for the sliders.
#[wasm_bindgen(js_name = controlTable, unchecked_return_type = "ControlRow[]")]
pub fn control_table() -> Result<JsValue, JsError> {
    let rows: Vec<_> = TABLE.iter().filter(|s| s.group == Group::Controls).collect();
    to_js(&rows)
}

/// Check one control value (in the control's unit); throws an Error naming the parameter, the
/// value and the valid range ("invalid bending = 3: valid range is [-2, 2] rad").
#[wasm_bindgen(js_name = checkControl)]
pub fn check_control(#[wasm_bindgen(unchecked_param_type = "ControlName")] name: &str, value: f64) -> Result<(), JsError> {
    let spec = control_spec(name)?;
    let mut p = Params::default();
    p.set(spec.id, value);
    p.controls.validate_against(&p.body).map_err(js_err)
}

/// Read one control's value from text (an HTML attribute, a form field), checked as
/// `checkControl` checks it: the number, or an Error naming the parameter, the text as given
/// and the valid range ("invalid bending = 'abc': valid range is a number in [-2, 2] rad").
/// Surrounding white space is ignored; nothing is clamped.
#[wasm_bindgen(js_name = parseControl)]
pub fn parse_control(#[wasm_bindgen(unchecked_param_type = "ControlName")] name: &str, text: &str) -> Result<f64, JsError> {
    let spec = control_spec(name)?;
    let value = decimal(text).ok_or_else(|| js_err(ParamError::text(spec.name, text, format!("a number in {}", spec.range_text()))))?;
    check_control(name, value)?;
    Ok(value)
}

/// Presets for the regimes the paper discusses, each with the regime it is in.
#[wasm_bindgen(unchecked_return_type = "Preset[]")]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&PRESETS)
}

/// Offsets into the frame buffer (`Simulation.framePtr()`) and the trace ring's capacity, by name.
#[wasm_bindgen(js_name = frameLayout, unchecked_return_type = "FrameLayout")]
pub fn frame_layout() -> Result<JsValue, JsError> {
    use offsets::*;
    let pairs: Vec<(&str, usize)> = vec![
        ("t", T),
        ("x", X),
        ("y", Y),
        ("yaw", YAW),
        ("vx", VX),
        ("vy", VY),
        ("omega", OMEGA),
        ("comHeight", COM_HEIGHT),
        ("totalLoad", TOTAL_LOAD),
        ("failed", FAILED),
        ("stanceCount", STANCE_COUNT),
        ("pendulum", PENDULUM),
        ("spine", SPINE),
        ("supportCount", SUPPORT_COUNT),
        ("support", SUPPORT),
        ("limbs", LIMBS),
        ("phase", PHASE),
        ("paw", PAW),
        ("target", TARGET),
        ("touchdown", TOUCHDOWN),
        ("load", LOAD),
        ("force", FORCE),
        ("phaseTime", PHASE_TIME),
        ("lateral", LATERAL),
        ("limbStride", LIMB_STRIDE),
        ("length", LEN),
        ("tracePoints", TRACE_POINTS),
    ];
    to_js(&pairs.into_iter().collect::<BTreeMap<_, _>>())
}

/// The turning strategies and their maxima (the paper's), for the figures view.
#[wasm_bindgen(unchecked_return_type = "StrategyRow[]")]
pub fn strategies() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        name: &'static str,
        title: &'static str,
        unit: &'static str,
        max: f64,
    }
    let rows: Vec<Row> = Strategy::ALL.iter().map(|s| Row { name: s.name(), title: s.title(), unit: s.unit(), max: s.max() }).collect();
    to_js(&rows)
}

/// Bodies the figure screen compares, built from Table 1's mouse by the `allometric` rule
/// (`experiments::scaling`, docs/SCALING.md): id, name, mass (g), the rule, and the whole body.
#[wasm_bindgen(unchecked_return_type = "BodyPreset[]")]
pub fn bodies() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: &'static str,
        name: &'static str,
        mass: f64,
        rule: &'static str,
        body: Body,
    }
    let rule = scaling::rule(scaling::PAGE_RULE).map_err(js_err)?;
    let rows = scaling::BODIES
        .iter()
        .map(|&(id, name, mass)| Ok(Row { id, name, mass, rule: rule.name, body: rule.body(mass)? }))
        .collect::<Result<Vec<_>, ParamError>>();
    to_js(&rows.map_err(js_err)?)
}

/// Courses the pilot can follow (`Simulation.setGoal`).
#[wasm_bindgen(unchecked_return_type = "CourseRow[]")]
pub fn courses() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: &'static str,
        name: &'static str,
        description: &'static str,
        radius: Option<f64>,
    }
    to_js(&vec![
        Row {
            id: "point",
            name: "To a point",
            description: "Click the canvas: the animal walks to that point.",
            radius: None,
        },
        Row {
            id: "corner",
            name: "Corner in a 40 x 40 cm arena",
            description: "Along a wall 8 cm from it, then a 90-degree left turn rounded to 6 cm, as in open-field arenas.",
            radius: None,
        },
        Row {
            id: "circle",
            name: "Circle",
            description: "One counter-clockwise lap of a circle of the given radius.",
            radius: Some(DEFAULT_RADIUS),
        },
        Row {
            id: "eight",
            name: "Figure eight",
            description: "A left lap, then a right lap, of circles of the given radius.",
            radius: Some(DEFAULT_RADIUS),
        },
    ])
}

/// The pilot's policies (`Simulation.setGoal`).
#[wasm_bindgen(unchecked_return_type = "PolicyRow[]")]
pub fn policies() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: String,
        name: String,
        description: String,
    }
    let kinds = Strategy::ALL.map(PolicyKind::Fixed).into_iter().chain([PolicyKind::Paper, PolicyKind::Best]);
    let rows: Vec<Row> = kinds
        .map(|k| {
            let name = match k {
                PolicyKind::Fixed(s) => format!("{} only", s.title()),
                PolicyKind::Paper => "Paper: by speed".into(),
                PolicyKind::Best => "Best configuration".into(),
            };
            Row { id: k.id(), name, description: k.describe() }
        })
        .collect();
    to_js(&rows)
}

/// What the pilot can be turning with; `tag` colours the COM trace (0: no pilot).
#[wasm_bindgen(unchecked_return_type = "ConfigurationRow[]")]
pub fn configurations() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        tag: u8,
        id: &'static str,
        name: &'static str,
    }
    let rows: Vec<Row> = std::iter::once(Row { tag: 0, id: "manual", name: "No pilot" })
        .chain(CONFIGURATIONS.iter().map(|c| Row { tag: c.tag(), id: c.id, name: c.name }))
        .collect();
    to_js(&rows)
}

/// Example schedules: {id, name, description, start (controls), text (JSON), schedule (parsed)}.
#[wasm_bindgen(js_name = exampleSchedules, unchecked_return_type = "ExampleSchedule[]")]
pub fn example_schedules() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: &'static str,
        name: &'static str,
        description: &'static str,
        start: Controls,
        /// The schedule as JSON text (`JSON.parse` it).
        text: &'static str,
    }
    let rows: Vec<Row> = schedule::examples()
        .into_iter()
        .map(|(id, name, description, json)| Row { id, name, description, start: schedule::example_start(id), text: json })
        .collect();
    let out = js_sys::Array::new();
    for r in &rows {
        let o = to_js(r)?;
        let parsed = js_sys::JSON::parse(r.text).map_err(|_| js_err(format!("example schedule '{}' is not JSON", r.id)))?;
        js_sys::Reflect::set(&o, &JsValue::from_str("schedule"), &parsed).map_err(|_| js_err("cannot build the example list"))?;
        out.push(&o);
    }
    Ok(out.into())
}

/// Largest push impulse (g cm/s).
#[wasm_bindgen(js_name = pushLimit)]
pub fn push_limit() -> f64 {
    MAX_PUSH
}
