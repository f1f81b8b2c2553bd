//! Courses for the steering controller: a path in the plane (a densely sampled polyline with
//! its signed curvature), laid out from the animal's pose, and the tracking of how far along it
//! the animal is and how far off it.

use crate::model::geometry::unit;
use crate::model::params::ParamError;
use glam::DVec2;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// Spacing of path samples (cm).
const SAMPLE: f64 = 0.25;
/// The goal counts as reached when the COM crosses the end line within this distance (cm).
pub const GOAL_RADIUS: f64 = 4.0;
/// Side of the square arena of the corner course, as in the mouse experiments (cm).
pub const ARENA: f64 = 40.0;
/// Distance of the corner course from the arena walls (cm), and the radius of its corner.
const WALL_CLEARANCE: f64 = 8.0;
const CORNER_RADIUS: f64 = 6.0;
/// Straight lead-in of the circle and the figure eight (cm): room to slow down before the turn,
/// as the corner course has its first straight.
pub const LEAD_IN: f64 = 10.0;
/// Default and valid radii of the circle and the figure eight (cm).
pub const DEFAULT_RADIUS: f64 = 10.0;
pub const RADIUS_RANGE: (f64, f64) = (2.0, 100.0);
/// How far ahead of its nearest point the tracking looks for the next nearest point (cm): far
/// enough to follow the animal, short enough never to jump across the figure eight's crossing.
const SEARCH_AHEAD: f64 = 15.0;
/// Farther than this from the path (cm), the animal is off course and its progress stops: a wide
/// circle also comes back to the start, but has not followed the course.
pub const TRACK_RADIUS: f64 = 10.0;
/// A run that was ever farther than this from the path (cm) did not follow the course, even if
/// it reached its end.
pub const OFF_COURSE: f64 = 15.0;

/// What to follow.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "course", rename_all = "snake_case")]
pub enum CourseSpec {
    /// Walk to a point: x cm ahead of the start and y cm to its left.
    Point { x: f64, y: f64 },
    /// A 90-degree left corner in a 40 x 40 cm arena: 8 cm from the walls, rounded to 6 cm.
    Corner,
    /// A 10-cm straight lead-in, then one counter-clockwise lap of a circle of this radius (cm).
    Circle { radius: f64 },
    /// A 10-cm lead-in, then a figure eight: a left lap, then a right lap, of this radius (cm).
    Eight { radius: f64 },
}

impl CourseSpec {
    pub const NAMES: &'static str = "point:X,Y, corner, circle:R, eight or eight:R";

    /// `corner`, `circle:R`, `eight`, `eight:R`, `point:X,Y` (the CLI's spelling).
    pub fn parse(text: &str) -> Result<CourseSpec, ParamError> {
        let bad = || ParamError::text("course", text, format!("one of {}", CourseSpec::NAMES));
        let (name, arg) = text.split_once(':').map_or((text, None), |(a, b)| (a, Some(b)));
        let number = |what: &str, s: &str| -> Result<f64, ParamError> {
            s.trim().parse::<f64>().map_err(|_| ParamError::text(what, s, format!("a number (in course '{text}')")))
        };
        let spec = match (name, arg) {
            ("corner", None) => CourseSpec::Corner,
            ("circle", Some(r)) => CourseSpec::Circle { radius: number("radius", r)? },
            ("eight", None) => CourseSpec::Eight { radius: DEFAULT_RADIUS },
            ("eight", Some(r)) => CourseSpec::Eight { radius: number("radius", r)? },
            ("point", Some(xy)) => {
                let (x, y) = xy.split_once(',').ok_or_else(bad)?;
                CourseSpec::Point { x: number("x", x)?, y: number("y", y)? }
            }
            _ => return Err(bad()),
        };
        spec.validate()?;
        Ok(spec)
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        let (lo, hi) = RADIUS_RANGE;
        match *self {
            CourseSpec::Circle { radius } | CourseSpec::Eight { radius } if !(radius.is_finite() && (lo..=hi).contains(&radius)) => {
                Err(ParamError::new("radius", radius, format!("[{lo}, {hi}] cm")))
            }
            CourseSpec::Point { x, y } => {
                for (name, v) in [("x", x), ("y", y)] {
                    if !(v.is_finite() && v.abs() <= 1e4) {
                        return Err(ParamError::new(name, v, "[-10000, 10000] cm".into()));
                    }
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Short label: `corner`, `circle:10`, `eight:10`, `point:3,4`.
    pub fn label(&self) -> String {
        match *self {
            CourseSpec::Point { x, y } => format!("point:{x},{y}"),
            CourseSpec::Corner => "corner".into(),
            CourseSpec::Circle { radius } => format!("circle:{radius}"),
            CourseSpec::Eight { radius } => format!("eight:{radius}"),
        }
    }
}

/// A course laid out in the world.
#[derive(Clone, Debug)]
pub struct Course {
    pub spec: CourseSpec,
    /// Path samples (cm), SAMPLE apart; for a point goal, the straight line to it.
    pub points: Vec<DVec2>,
    /// Signed path curvature at each sample (1/cm, positive to the left).
    pub curvature: Vec<f64>,
    /// Arena corners (cm), counter-clockwise, for the corner course.
    pub arena: Option<[DVec2; 4]>,
}

/// Pieces of a path in the animal's starting frame (x forward, y left).
enum Piece {
    Line(f64),
    /// An arc of this length (cm) with this signed curvature (1/cm).
    Arc(f64, f64),
}

impl Course {
    /// Lay the course out from a pose: position (cm) and heading (rad).
    pub fn new(spec: CourseSpec, pos: DVec2, heading: f64) -> Result<Course, ParamError> {
        spec.validate()?;
        let frame = |p: DVec2| pos + unit(heading).rotate(p);
        let (pieces, arena) = match spec {
            CourseSpec::Point { x, y } => {
                let d = frame(DVec2::new(x, y)) - pos;
                let n = ((d.length() / SAMPLE).ceil() as usize).max(1);
                let points: Vec<DVec2> = (0..=n).map(|k| pos + d * (k as f64 / n as f64)).collect();
                let curvature = vec![0.0; points.len()];
                return Ok(Course { spec, points, curvature, arena: None });
            }
            CourseSpec::Corner => {
                // Start 4 cm from the west wall, 8 cm from the south wall, heading east; turn
                // left 8 cm from the east wall and end 4 cm from the north wall.
                let c = WALL_CLEARANCE;
                let straight1 = ARENA - c - CORNER_RADIUS - 4.0;
                let straight2 = ARENA - 4.0 - c - CORNER_RADIUS;
                let origin = DVec2::new(4.0, c);
                let walls = [DVec2::new(0.0, 0.0), DVec2::new(ARENA, 0.0), DVec2::new(ARENA, ARENA), DVec2::new(0.0, ARENA)];
                let arena = walls.map(|w| frame(w - origin));
                (vec![Piece::Line(straight1), Piece::Arc(FRAC_PI_2 * CORNER_RADIUS, 1.0 / CORNER_RADIUS), Piece::Line(straight2)], Some(arena))
            }
            CourseSpec::Circle { radius } => (vec![Piece::Line(LEAD_IN), Piece::Arc(2.0 * PI * radius, 1.0 / radius)], None),
            CourseSpec::Eight { radius } => {
                (vec![Piece::Line(LEAD_IN), Piece::Arc(2.0 * PI * radius, 1.0 / radius), Piece::Arc(2.0 * PI * radius, -1.0 / radius)], None)
            }
        };
        let (mut points, mut curvature) = (vec![frame(DVec2::ZERO)], vec![0.0]);
        let (mut p, mut psi) = (DVec2::ZERO, 0.0_f64);
        for piece in pieces {
            let (len, k) = match piece {
                Piece::Line(l) => (l, 0.0),
                Piece::Arc(l, k) => (l, k),
            };
            let n = ((len / SAMPLE).ceil() as usize).max(1);
            let ds = len / n as f64;
            let start = (p, psi);
            for j in 1..=n {
                let s = j as f64 * ds;
                // Exact arc (or line) from the piece's start, so long arcs do not drift.
                let (q, a) = if k == 0.0 {
                    (start.0 + unit(start.1) * s, start.1)
                } else {
                    let a = start.1 + k * s;
                    let c = start.0 + unit(start.1 + FRAC_PI_2) / k;
                    (c + unit(a - FRAC_PI_2) / k, a)
                };
                p = q;
                psi = a;
                points.push(frame(q));
                curvature.push(k);
            }
        }
        Ok(Course { spec, points, curvature, arena })
    }

    /// Whether the path itself is the task (path error counts), or only its end (point goal).
    pub fn follow_path(&self) -> bool {
        !matches!(self.spec, CourseSpec::Point { .. })
    }

    /// Path length (cm).
    pub fn length(&self) -> f64 {
        self.points.windows(2).map(|w| w[0].distance(w[1])).sum()
    }

    pub fn end(&self) -> DVec2 {
        self.points[self.points.len() - 1]
    }

    /// The path sample nearest to `pos` among those up to SEARCH_AHEAD cm on from sample i.
    pub fn nearest_from(&self, i: usize, pos: DVec2) -> usize {
        let hi = (i + ((SEARCH_AHEAD / SAMPLE) as usize).max(1)).min(self.points.len() - 1);
        (i..=hi).min_by(|&a, &b| self.points[a].distance_squared(pos).total_cmp(&self.points[b].distance_squared(pos))).unwrap_or(i)
    }

    /// Unit tangent at sample `i`.
    fn tangent(&self, i: usize) -> DVec2 {
        let n = self.points.len();
        let (a, b) = if i + 1 < n { (i, i + 1) } else { (n - 2, n - 1) };
        (self.points[b] - self.points[a]).normalize_or(DVec2::X)
    }

    /// Largest |curvature| of the path between samples i and the one `ahead` cm further on.
    pub fn curvature_ahead(&self, i: usize, ahead: f64) -> f64 {
        let n = ((ahead / SAMPLE).ceil() as usize).max(1);
        self.curvature[i.min(self.curvature.len() - 1)..(i + n + 1).min(self.curvature.len())].iter().fold(0.0, |m, k| m.max(k.abs()))
    }

    /// The point `ahead` cm along the path from sample i; past the end, along its last tangent.
    pub fn point_ahead(&self, i: usize, ahead: f64) -> DVec2 {
        let last = self.points.len() - 1;
        let j = i + (ahead / SAMPLE).round() as usize;
        if j <= last {
            self.points[j]
        } else {
            self.end() + self.tangent(last) * ((j - last) as f64 * SAMPLE)
        }
    }
}

/// Where the animal is along a course.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracker {
    /// Index of the nearest path sample; it only moves forward.
    pub index: usize,
    /// Distance from the COM to that sample (cm).
    pub error: f64,
    /// The COM has crossed the line through the path's end, perpendicular to it.
    pub past_end: bool,
}

impl Tracker {
    pub fn new() -> Tracker {
        Tracker { index: 0, error: 0.0, past_end: false }
    }

    /// Follow the COM at `pos` one step on.
    pub fn update(&mut self, course: &Course, pos: DVec2) {
        let n = course.points.len();
        let window = ((SEARCH_AHEAD / SAMPLE) as usize).max(1);
        let hi = (self.index + window).min(n - 1);
        let (mut best, mut best_d) = (self.index, f64::INFINITY);
        for i in self.index..=hi {
            let d = course.points[i].distance_squared(pos);
            if d < best_d {
                best = i;
                best_d = d;
            }
        }
        self.error = best_d.sqrt();
        if self.error > TRACK_RADIUS {
            self.error = course.points[self.index].distance(pos).min(self.error);
            return;
        }
        self.index = best;
        if best == n - 1 {
            let t = course.tangent(n - 1);
            self.past_end = (pos - course.end()).dot(t) >= 0.0;
        }
    }

    /// Fraction of the path covered (0 to 1).
    pub fn progress(&self, course: &Course) -> f64 {
        self.index as f64 / (course.points.len() - 1).max(1) as f64
    }
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_validate_courses() {
        assert_eq!(CourseSpec::parse("corner").unwrap(), CourseSpec::Corner);
        assert_eq!(CourseSpec::parse("circle:12.5").unwrap(), CourseSpec::Circle { radius: 12.5 });
        assert_eq!(CourseSpec::parse("eight").unwrap(), CourseSpec::Eight { radius: DEFAULT_RADIUS });
        assert_eq!(CourseSpec::parse("point:3,-4").unwrap(), CourseSpec::Point { x: 3.0, y: -4.0 });
        let e = CourseSpec::parse("circle:1").unwrap_err().to_string();
        assert_eq!(e, "invalid radius = 1: valid range is [2, 100] cm");
        assert!(CourseSpec::parse("circle").unwrap_err().to_string().contains("course"));
        assert!(CourseSpec::parse("circle:abc").unwrap_err().to_string().contains("radius"));
        assert!(CourseSpec::parse("square").is_err());
    }

    #[test]
    fn circle_closes_and_has_the_right_radius_and_length() {
        let c = Course::new(CourseSpec::Circle { radius: 10.0 }, DVec2::new(1.0, 2.0), 0.3).unwrap();
        let entry = DVec2::new(1.0, 2.0) + unit(0.3) * LEAD_IN;
        let centre = entry + unit(0.3 + FRAC_PI_2) * 10.0;
        for (p, k) in c.points.iter().zip(&c.curvature) {
            if *k != 0.0 {
                assert!((p.distance(centre) - 10.0).abs() < 1e-9);
            }
        }
        assert!(c.end().distance(entry) < 1e-9);
        assert!((c.length() - LEAD_IN - 2.0 * PI * 10.0).abs() < 0.01);
    }

    #[test]
    fn corner_fits_the_arena_and_turns_left_90_degrees() {
        let c = Course::new(CourseSpec::Corner, DVec2::ZERO, 0.0).unwrap();
        let arena = c.arena.unwrap();
        assert_eq!(arena[0], DVec2::new(-4.0, -8.0));
        let end = c.end();
        assert!((end - DVec2::new(28.0, 28.0)).length() < 1e-9, "{end}");
        assert!((c.tangent(c.points.len() - 1) - DVec2::Y).length() < 1e-9);
        assert!(c.points.iter().all(|p| p.x > arena[0].x && p.x < arena[2].x && p.y > arena[0].y && p.y < arena[2].y));
        assert!((c.curvature_ahead(0, 100.0) - 1.0 / 6.0).abs() < 1e-12);
        assert_eq!(c.curvature_ahead(0, 5.0), 0.0);
    }

    #[test]
    fn tracker_moves_forward_and_does_not_jump_across_the_eight() {
        let c = Course::new(CourseSpec::Eight { radius: 10.0 }, DVec2::ZERO, 0.0).unwrap();
        let mut t = Tracker::new();
        // Walk the first lap: at its end the COM is back at the crossing, which is also the start
        // of the second lap but never the (far-away in index) final end.
        let lead = (LEAD_IN / SAMPLE) as usize;
        let lap = lead + (c.points.len() - lead) / 2;
        for i in (0..=lap).step_by(8) {
            t.update(&c, c.points[i] + DVec2::new(0.0, 0.3));
        }
        let want = lap as f64 / (c.points.len() - 1) as f64;
        assert!((t.progress(&c) - want).abs() < 0.02, "{} vs {want}", t.progress(&c));
        assert!(!t.past_end);
        assert!(t.error < 0.4);
    }
}
