//! Controls for a person watching (the page) and for the pilot: the protocol's start, shorter,
//! then every change of the target slewed at a bounded rate (docs/MODEL.md point 12).

use crate::model::params::{Controls, Group, Params, TABLE};
use crate::model::protocol::{estimated_stride_period, Protocol};

/// Controls for an interactive run. The start follows the protocol: straight walking through
/// the warm-up, then the turning asymmetry ramped in. After that, every change of the target
/// is slewed: each control moves toward it at most its whole range per `SLEW_TIME`, so a
/// slider dragged end to end does not hit the model as a step.
#[derive(Clone, Copy, Debug)]
pub struct Steering {
    target: Controls,
    applied: Controls,
    start: Protocol,
    /// Seconds for each control (in TABLE order) to cross its whole range.
    slew_time: [f64; 5],
}

/// Time (s) for a control to cross its whole range after the start.
pub const SLEW_TIME: f64 = 4.0;

impl Steering {
    /// Steering toward `params.controls`, from a start at time 0: a shorter start than the
    /// measuring protocol's (3 strides straight, 3 strides of ramp), for a person watching.
    pub fn new(params: &Params) -> Steering {
        let stride = estimated_stride_period(params);
        let start = Protocol { warmup: 3.0 * stride, ramp: 3.0 * stride, settle: 0.0, measure: 0.0 };
        Steering {
            target: params.controls,
            applied: params.controls.with_asymmetry_gain(0.0),
            start,
            slew_time: [SLEW_TIME; 5],
        }
    }

    /// Let the controls cross their range in these times (s, > 0; in the order propulsion,
    /// bending, lateral force, lateral shift, axial shift).
    pub fn set_slew_times(&mut self, slew_time: [f64; 5]) {
        self.slew_time = slew_time.map(|t| t.max(1e-3));
    }

    /// Take these controls as both the target and the applied value (a schedule sets them).
    pub fn hold(&mut self, controls: Controls) {
        self.target = controls;
        self.applied = controls;
    }

    pub fn target(&self) -> &Controls {
        &self.target
    }
    pub fn applied(&self) -> &Controls {
        &self.applied
    }
    /// Seconds from the start until the asymmetry is fully in (warm-up plus ramp).
    pub fn start_end(&self) -> f64 {
        self.start.warmup + self.start.ramp
    }

    /// Where the start is at time t: "warm-up", "ramp", or "steering" once it is over.
    pub fn stage(&self, t: f64) -> &'static str {
        if t < self.start.warmup {
            "warm-up"
        } else if t < self.start_end() {
            "ramp"
        } else {
            "steering"
        }
    }

    /// A new target (already validated).
    pub fn set_target(&mut self, target: Controls) {
        self.target = target;
    }

    /// The controls to apply at time `t`, `dt` seconds after the previous call.
    pub fn update(&mut self, t: f64, dt: f64) -> Controls {
        if t < self.start_end() {
            // The start: propulsion and axial shift at once, the asymmetry on the protocol's ramp.
            self.applied = self.target.with_asymmetry_gain(self.start.gain(t));
            return self.applied;
        }
        let mut p = Params { controls: self.applied, ..Params::default() };
        let goal = Params { controls: self.target, ..Params::default() };
        for (s, slew) in TABLE.iter().filter(|s| s.group == Group::Controls).zip(self.slew_time) {
            let (now, goal) = (p.get(s.id), goal.get(s.id));
            let max_step = (s.max - s.min) * dt / slew;
            p.set(s.id, now + (goal - now).clamp(-max_step, max_step));
        }
        self.applied = p.controls;
        self.applied
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steering_starts_like_the_protocol_then_slews() {
        let mut p = Params::default();
        p.controls.bending = 0.5;
        p.controls.axial_shift = 1.0;
        let mut s = Steering::new(&p);
        assert_eq!(s.update(0.0, 0.0).bending, 0.0);
        assert_eq!(s.update(0.0, 0.0).axial_shift, 1.0);
        let end = s.start_end();
        assert!((s.update(end - 0.5 * s.start.ramp, 0.01).bending - 0.25).abs() < 1e-12);
        let mut t = 0.0;
        while t < end + 0.1 {
            t += 0.01;
            s.update(t, 0.01);
        }
        assert_eq!(s.applied().bending, 0.5);
        // A jump of the target moves the applied value by at most range * dt / SLEW_TIME.
        s.set_target(Controls { bending: -2.0, ..p.controls });
        let mut last = s.update(t, 0.01).bending;
        assert!((last - (0.5 - 4.0 * 0.01 / SLEW_TIME)).abs() < 1e-12);
        for _ in 0..1000 {
            t += 0.01;
            let b = s.update(t, 0.01).bending;
            assert!(b <= last && b >= -2.0);
            last = b;
        }
        assert_eq!(last, -2.0);
    }

    #[test]
    fn each_control_slews_at_its_own_rate() {
        let p = Params {
            controls: Controls { propulsion: 300.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let mut s = Steering::new(&p);
        s.set_slew_times([2.0, 1.0, 2.0, 4.0, 4.0]);
        let t = s.start_end() + 1.0;
        s.hold(p.controls);
        s.set_target(Controls { propulsion: 1000.0, bending: 1.0, lateral_force: 200.0, lateral_shift: 0.5, axial_shift: 0.0 });
        let c = s.update(t, 0.01);
        let range = |name: &str| TABLE.iter().find(|r| r.name == name).map(|r| r.max - r.min).unwrap();
        assert!((c.propulsion - (300.0 + range("propulsion") * 0.01 / 2.0)).abs() < 1e-9);
        assert!((c.bending - range("bending") * 0.01 / 1.0).abs() < 1e-12);
        assert!((c.lateral_force - range("lateral-force") * 0.01 / 2.0).abs() < 1e-9);
        assert!((c.lateral_shift - range("lateral-shift") * 0.01 / 4.0).abs() < 1e-12);
        assert!((c.axial_shift - (1.0 - range("axial-shift") * 0.01 / 4.0)).abs() < 1e-12);
    }
}
