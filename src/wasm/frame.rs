//! The per-frame drawing data: a flat `f64` buffer that JavaScript reads through a typed-array
//! view over wasm memory, at offsets it gets from `frameLayout()`.

use crate::model::dynamics::Snapshot;
use crate::model::limbs::Phase;

/// Frame buffer layout: offsets into the `f64` frame, shared with JavaScript by `frameLayout()`.
pub(super) mod offsets {
    pub const T: usize = 0;
    pub const X: usize = 1;
    pub const Y: usize = 2;
    pub const YAW: usize = 3;
    pub const VX: usize = 4;
    pub const VY: usize = 5;
    pub const OMEGA: usize = 6;
    pub const COM_HEIGHT: usize = 7;
    pub const TOTAL_LOAD: usize = 8;
    pub const FAILED: usize = 9;
    pub const STANCE_COUNT: usize = 10;
    pub const PENDULUM: usize = 11; // x, y
    pub const SPINE: usize = 13; // rear x, y, apex x, y, front x, y
    pub const SUPPORT_COUNT: usize = 19;
    pub const SUPPORT: usize = 20; // up to 4 points x, y
    pub const LIMBS: usize = 28;
    // Per limb, LF RF LH RH, LIMB_STRIDE values from LIMBS + i * LIMB_STRIDE:
    pub const PHASE: usize = 0; // 1 stance, 0 swing
    pub const PAW: usize = 1; // x, y
    pub const TARGET: usize = 3; // x, y
    pub const TOUCHDOWN: usize = 5; // x, y
    pub const LOAD: usize = 7;
    pub const FORCE: usize = 8; // x, y
    pub const PHASE_TIME: usize = 10;
    pub const LATERAL: usize = 11; // x, y: the lateral-force part of FORCE
    pub const LIMB_STRIDE: usize = 13;
    pub const LEN: usize = LIMBS + 4 * LIMB_STRIDE;
}

/// Capacity of the COM trace ring, in points.
pub(super) const TRACE_POINTS: usize = 4000;
/// Simulated time (s) between COM trace points.
pub(super) const TRACE_INTERVAL: f64 = 0.02;
/// Footfall events kept for readouts and the diagram.
pub(super) const EVENTS_KEPT: usize = 4000;

pub(super) fn fill_frame(buf: &mut [f64], s: &Snapshot) {
    use offsets::*;
    buf.fill(0.0);
    buf[T] = s.t;
    buf[X] = s.pos.x;
    buf[Y] = s.pos.y;
    buf[YAW] = s.yaw;
    buf[VX] = s.vel.x;
    buf[VY] = s.vel.y;
    buf[OMEGA] = s.omega;
    buf[COM_HEIGHT] = s.com_height;
    buf[TOTAL_LOAD] = s.total_load;
    buf[FAILED] = if s.failure.is_some() { 1.0 } else { 0.0 };
    buf[STANCE_COUNT] = s.limbs.iter().filter(|l| l.phase == Phase::Stance).count() as f64;
    buf[PENDULUM] = s.pendulum_force.x;
    buf[PENDULUM + 1] = s.pendulum_force.y;
    for (k, p) in s.spine.iter().enumerate() {
        buf[SPINE + 2 * k] = p.x;
        buf[SPINE + 2 * k + 1] = p.y;
    }
    buf[SUPPORT_COUNT] = s.support.len().min(4) as f64;
    for (k, p) in s.support.iter().take(4).enumerate() {
        buf[SUPPORT + 2 * k] = p.x;
        buf[SUPPORT + 2 * k + 1] = p.y;
    }
    for (i, l) in s.limbs.iter().enumerate() {
        let o = LIMBS + i * LIMB_STRIDE;
        buf[o + PHASE] = if l.phase == Phase::Stance { 1.0 } else { 0.0 };
        for (off, v) in [(PAW, l.paw), (TARGET, l.target), (TOUCHDOWN, l.touchdown), (FORCE, l.force), (LATERAL, l.lateral)] {
            buf[o + off] = v.x;
            buf[o + off + 1] = v.y;
        }
        buf[o + LOAD] = l.load;
        buf[o + PHASE_TIME] = l.phase_time;
    }
}
