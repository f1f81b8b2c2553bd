//! Vertical limb loads (Eqs. 3-6), the two-limb inverted pendulum (Eq. 1's F_p, Eq. 5) and the
//! support polygon.

use glam::DVec2;

/// Sum over limbs as (fore pair) + (hind pair), so that the mirror image of a configuration
/// gives the mirror image of the sum bit for bit.
#[inline]
pub fn pair_sum<T: Copy + std::ops::Add<Output = T>>(items: &[Option<T>; 4], zero: T) -> T {
    let pair = |a: Option<T>, b: Option<T>| match (a, b) {
        (Some(a), Some(b)) => a + b,
        (Some(a), None) | (None, Some(a)) => a,
        (None, None) => zero,
    };
    pair(items[0], items[1]) + pair(items[2], items[3])
}

/// Loads of three or four stance paws (Eqs. 3-4): total mg, zero pitch and roll torque about
/// the COM; with four paws the solution with the least sum of squares (Lagrange multipliers).
/// The solution G = A^T (A A^T)^-1 b, A = [1; x_i - x_c; y_i - y_c], b = (mg, 0, 0), is
/// affine in the COM position, so it is kept as G_i = c0 + c1 (x_c - ox) + c2 (y_c - oy)
/// about the paws' centroid o.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadMap {
    pub origin: DVec2,
    /// Coefficients per limb (zero for limbs not in stance).
    pub coef: [[f64; 3]; 4],
}

impl LoadMap {
    /// The map for the paws present (indexed by limb); None for fewer than three paws or
    /// collinear ones.
    pub fn new(paws: &[Option<DVec2>; 4], weight: f64) -> Option<LoadMap> {
        let n = paws.iter().flatten().count();
        if n < 3 {
            return None;
        }
        let origin = pair_sum(paws, DVec2::ZERO) / n as f64;
        let rel = paws.map(|p| p.map(|p| p - origin));
        let sum = |f: &dyn Fn(DVec2) -> f64| pair_sum(&rel.map(|r| r.map(f)), 0.0);
        let (sx, sy) = (sum(&|r| r.x), sum(&|r| r.y));
        let (sxx, sxy, syy) = (sum(&|r| r.x * r.x), sum(&|r| r.x * r.y), sum(&|r| r.y * r.y));
        let nf = n as f64;
        // Inverse of the symmetric M = A0 A0^T = [[n, sx, sy], [sx, sxx, sxy], [sy, sxy, syy]].
        let c00 = sxx * syy - sxy * sxy;
        let c01 = sxy * sy - sx * syy;
        let c02 = sx * sxy - sxx * sy;
        let c11 = nf * syy - sy * sy;
        let c12 = sx * sy - nf * sxy;
        let c22 = nf * sxx - sx * sx;
        let det = nf * c00 + sx * c01 + sy * c02;
        let scale = sxx + syy;
        if !(det.abs() > 1e-12 * scale * scale) {
            return None;
        }
        let k = weight / det;
        let inv = [[c00 * k, c01 * k, c02 * k], [c01 * k, c11 * k, c12 * k], [c02 * k, c12 * k, c22 * k]];
        let mut coef = [[0.0; 3]; 4];
        for (c, r) in coef.iter_mut().zip(rel) {
            if let Some(r) = r {
                for l in 0..3 {
                    c[l] = inv[0][l] + r.x * inv[1][l] + r.y * inv[2][l];
                }
            }
        }
        Some(LoadMap { origin, coef })
    }

    /// Load of limb i (dyn) with the COM at `com`.
    #[inline]
    pub fn load(&self, i: usize, com: DVec2) -> f64 {
        let (c, r) = (&self.coef[i], com - self.origin);
        c[0] + c[1] * r.x + c[2] * r.y
    }

    /// dG_i/dt (dyn/s) for the COM moving at `vel`.
    #[inline]
    pub fn rate(&self, i: usize, vel: DVec2) -> f64 {
        let c = &self.coef[i];
        c[1] * vel.x + c[2] * vel.y
    }
}

/// Two-limb support: the line through paws `a` and `b`, fixed on the ground for the phase.
#[derive(Clone, Copy, Debug)]
pub struct SupportLine {
    /// Midpoint of the two paws.
    pub mid: DVec2,
    /// Unit vector from a to b.
    pub along: DVec2,
    /// Unit normal (left of `along`); z is measured along it.
    pub normal: DVec2,
    pub length: f64,
    /// Inverted-pendulum arm R^2 = z0^2 + H^2, fixed at the start of the phase.
    pub arm_sq: f64,
}

/// The two-limb state of the COM relative to its support line.
#[derive(Clone, Copy, Debug)]
pub struct TwoLimb {
    /// Signed distance z of the COM from the support line (cm).
    pub z: f64,
    /// Position of the COM's projection along the line, in line lengths from the midpoint:
    /// -1/2 at paw a, +1/2 at paw b.
    pub offset: f64,
    /// COM velocity v_p perpendicular to the line (cm/s).
    pub v_perp: f64,
    /// COM height h_c = sqrt(R^2 - z^2) (cm), 0 if |z| >= R.
    pub com_height: f64,
}

impl SupportLine {
    /// The support line of paws a and b for a phase that starts with the COM at `com` and the
    /// body at height `height`.
    pub fn new(a: DVec2, b: DVec2, com: DVec2, height: f64) -> SupportLine {
        let d = b - a;
        let length = d.length();
        let along = if length > 0.0 { d / length } else { DVec2::X };
        let normal = along.perp();
        let mid = (a + b) * 0.5;
        let z0 = (com - mid).dot(normal);
        SupportLine { mid, along, normal, length, arm_sq: z0 * z0 + height * height }
    }

    pub fn state(&self, com: DVec2, vel: DVec2) -> TwoLimb {
        let r = com - self.mid;
        let z = r.dot(self.normal);
        let hc2 = self.arm_sq - z * z;
        TwoLimb {
            z,
            offset: if self.length > 0.0 { r.dot(self.along) / self.length } else { 0.0 },
            v_perp: vel.dot(self.normal),
            com_height: if hc2 > 0.0 { hc2.sqrt() } else { 0.0 },
        }
    }

    /// Signed distance z of `com` from the line (cm).
    #[inline]
    pub fn z(&self, com: DVec2) -> f64 {
        (com - self.mid).dot(self.normal)
    }

    /// The inverted-pendulum force F_p = m g z / H along the normal, away from the line (Eq. 1).
    pub fn pendulum_force(&self, z: f64, mass: f64, gravity: f64, height: f64) -> DVec2 {
        self.normal * (mass * gravity * z / height)
    }

    /// Rate of change of the projection's offset along the line (1/s).
    pub fn offset_rate(&self, vel: DVec2) -> f64 {
        if self.length > 0.0 {
            vel.dot(self.along) / self.length
        } else {
            0.0
        }
    }
}

impl TwoLimb {
    /// Total load G_tot = m g cos(phi) - m v_p^2 / H (Eq. 5), cos(phi) = h_c / R.
    pub fn total_load(&self, line: &SupportLine, mass: f64, gravity: f64, height: f64) -> f64 {
        mass * gravity * self.com_height / line.arm_sq.sqrt() - mass * self.v_perp * self.v_perp / height
    }

    /// Loads of paws a and b from G_a s_a = G_b s_b (Eq. 6), s measured from the COM's
    /// projection; negative when the projection falls outside the segment.
    pub fn split(&self, total: f64) -> (f64, f64) {
        (total * (0.5 - self.offset), total * (0.5 + self.offset))
    }

    /// dG_tot/dt for the COM acceleration `a_perp` perpendicular to the line: the derivative of
    /// Eq. 5 with dh_c/dt = -(z / h_c) v_p and R fixed.
    pub fn total_load_rate(&self, line: &SupportLine, a_perp: f64, mass: f64, gravity: f64, height: f64) -> f64 {
        let arm = line.arm_sq.sqrt();
        let dhc = if self.com_height > 0.0 { -self.z * self.v_perp / self.com_height } else { 0.0 };
        mass * gravity * dhc / arm - 2.0 * mass * self.v_perp * a_perp / height
    }
}

/// Convex hull of the stance paws, counter-clockwise (the support polygon; 0-4 points).
pub fn support_polygon(points: &[DVec2]) -> Vec<DVec2> {
    let mut p: Vec<DVec2> = points.to_vec();
    if p.len() < 3 {
        return p;
    }
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<DVec2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        for &q in &p {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
        if pass == 0 {
            p.reverse();
        }
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    const MG: f64 = 25_000.0;

    fn loads_at_origin(paws: &[Option<DVec2>; 4]) -> [f64; 4] {
        let map = LoadMap::new(paws, MG).expect("not collinear");
        [0, 1, 2, 3].map(|i| map.load(i, DVec2::ZERO))
    }

    #[test]
    fn symmetric_four_limb_stance_loads_equally() {
        let rel = [DVec2::new(2.5, 1.0), DVec2::new(2.5, -1.0), DVec2::new(-2.5, 1.0), DVec2::new(-2.5, -1.0)];
        let g = loads_at_origin(&rel.map(Some));
        for gi in g {
            assert!((gi - MG / 4.0).abs() < 1e-9, "{g:?}");
        }
    }

    #[test]
    fn four_limb_loads_balance_and_are_least_norm() {
        let rel = [DVec2::new(3.75, 1.0), DVec2::new(1.25, -1.0), DVec2::new(-2.5, 1.0), DVec2::new(0.0, -1.0)];
        let g = loads_at_origin(&rel.map(Some));
        let sum: f64 = g.iter().sum();
        let torque = rel.iter().zip(&g).fold(DVec2::ZERO, |t, (r, gi)| t + *r * *gi);
        assert!((sum - MG).abs() < 1e-8 && torque.length() < 1e-8);
        // Any other balanced solution differs by a null-space vector and has a larger norm.
        let norm: f64 = g.iter().map(|x| x * x).sum();
        // Null space of [1; x; y] for these paws: solve numerically by perturbing along it.
        let m = [[1.0, 1.0, 1.0], [rel[0].x, rel[1].x, rel[2].x], [rel[0].y, rel[1].y, rel[2].y]];
        let rhs = [-1.0, -rel[3].x, -rel[3].y];
        let det3 = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let d = det3(m);
        let mut null = [0.0, 0.0, 0.0, 1.0];
        for c in 0..3 {
            let mut mc = m;
            for r in 0..3 {
                mc[r][c] = rhs[r];
            }
            null[c] = det3(mc) / d;
        }
        for eps in [-50.0, 50.0] {
            let other: f64 = g.iter().zip(null).map(|(gi, ni)| (gi + eps * ni).powi(2)).sum();
            assert!(other > norm);
        }
    }

    #[test]
    fn three_limb_triangle_known_values() {
        // LF, RF and LH down, RH in swing.
        let tri = |a: DVec2, b: DVec2, c: DVec2| [Some(a), Some(b), Some(c), None];
        let g = loads_at_origin(&tri(DVec2::new(2.0, -1.0 / 3.0), DVec2::new(-1.0, 5.0 / 3.0), DVec2::new(-1.0, -4.0 / 3.0)));
        // The COM is the centroid of this triangle, so each paw carries a third.
        for gi in &g[..3] {
            assert!((gi - MG / 3.0).abs() < 1e-9, "{g:?}");
        }
        assert_eq!(g[3], 0.0);
        // Known values: paws (3, 0), (0, 2), (0, -1); the COM at the origin lies on the edge
        // of paws 2-3, so paw 1 (opposite that edge) carries nothing and paws 2, 3 split mg
        // in the inverse ratio of their distances, 1 : 2.
        let g = loads_at_origin(&tri(DVec2::new(3.0, 0.0), DVec2::new(0.0, 2.0), DVec2::new(0.0, -1.0)));
        assert!(g[0].abs() < 1e-9 && (g[1] - MG / 3.0).abs() < 1e-9 && (g[2] - 2.0 * MG / 3.0).abs() < 1e-9, "{g:?}");
        // A COM at (1, 0.5): barycentric weights 1/3, 7/18, 5/18.
        let map = LoadMap::new(&tri(DVec2::new(3.0, 0.0), DVec2::new(0.0, 2.0), DVec2::new(0.0, -1.0)), MG).unwrap();
        let want = [1.0 / 3.0, 7.0 / 18.0, 5.0 / 18.0];
        for (i, w) in want.iter().enumerate() {
            assert!((map.load(i, DVec2::new(1.0, 0.5)) - w * MG).abs() < 1e-8);
        }
        // Collinear paws have no solution.
        assert!(LoadMap::new(&tri(DVec2::new(1.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(-1.0, 0.0)), MG).is_none());
    }

    #[test]
    fn two_limb_loads_follow_eqs_5_and_6() {
        let (m, g, h) = (25.0, 1000.0, 3.0);
        // Support line along x from (0,0) to (4,0); COM 0.3 cm to its left at x = 1.
        let com = DVec2::new(1.0, 0.3);
        let line = SupportLine::new(DVec2::ZERO, DVec2::new(4.0, 0.0), com, h);
        let vel = DVec2::new(10.0, 2.0);
        let s = line.state(com, vel);
        assert!((s.z - 0.3).abs() < 1e-12 && (s.offset + 0.25).abs() < 1e-12 && (s.v_perp - 2.0).abs() < 1e-12);
        // At the start of the phase h_c = H, so cos(phi) = H / sqrt(z^2 + H^2).
        let cos_phi = h / (0.09f64 + 9.0).sqrt();
        let total = s.total_load(&line, m, g, h);
        assert!((total - (m * g * cos_phi - m * 4.0 / h)).abs() < 1e-9);
        // Eq. 6: G_a s_a = G_b s_b with s_a = 1, s_b = 3.
        let (ga, gb) = s.split(total);
        assert!((ga * 1.0 - gb * 3.0).abs() < 1e-9 && (ga + gb - total).abs() < 1e-9);
        // The COM moving away from the line lowers h_c (R held) and, with outward
        // acceleration, the total load falls.
        let later = line.state(DVec2::new(1.0, 0.5), vel);
        assert!(later.com_height < h && (later.com_height.powi(2) + 0.25 - line.arm_sq).abs() < 1e-12);
        assert!(s.total_load_rate(&line, 5.0, m, g, h) < 0.0);
        assert!(s.total_load_rate(&line, -500.0, m, g, h) > 0.0);
    }

    #[test]
    fn pendulum_force_points_away_from_the_support_line() {
        let (m, g, h) = (25.0, 1000.0, 3.0);
        for com in [DVec2::new(1.0, 0.4), DVec2::new(2.0, -0.7)] {
            let line = SupportLine::new(DVec2::new(-1.0, -1.0), DVec2::new(4.0, 1.0), com, h);
            let s = line.state(com, DVec2::ZERO);
            let f = line.pendulum_force(s.z, m, g, h);
            // Along the perpendicular from the line to the COM, magnitude m g |z| / H.
            let foot = line.mid + line.along * (s.offset * line.length);
            let away = (com - foot).normalize();
            assert!((f.normalize() - away).length() < 1e-12);
            assert!((f.length() - m * g * s.z.abs() / h).abs() < 1e-9);
        }
    }

    #[test]
    fn support_polygon_is_the_convex_hull() {
        let pts = [DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(1.0, 0.5), DVec2::new(2.0, 2.0), DVec2::new(0.0, 2.0)];
        let hull = support_polygon(&pts);
        assert_eq!(hull.len(), 4);
        assert!(!hull.contains(&DVec2::new(1.0, 0.5)));
        let area: f64 = (0..hull.len()).map(|i| hull[i].perp_dot(hull[(i + 1) % hull.len()])).sum::<f64>() / 2.0;
        assert!((area - 4.0).abs() < 1e-12, "counter-clockwise, area 4: {area}");
    }
}
