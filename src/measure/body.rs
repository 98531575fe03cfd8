//! Rigid-body observables of a body made of point masses: mass, centre of mass, momentum,
//! angular momentum, moment of inertia, angular velocity, and the split of the kinetic
//! energy into translational, rotational and internal parts.
//!
//! All functions read plain structure-of-arrays slices (`x`, `y`, `vx`, `vy`, `mass`,
//! indexed by the global point number) and a body given as its point indices (any
//! [`PointIndices`]: a `&[u32]`, a `Vec<u32>`, a `Range<u32>` or a `Range<usize>`).
//!
//! Units: lengths in R (disk radius), speeds in c, masses in the point mass m, time in
//! R/c, energies in m c², angular momentum in m R c, moment of inertia in m R²,
//! angular velocity in rad per (R/c). Angles and angular quantities are counter-clockwise
//! positive (z axis out of the x–y plane).
//!
//! # Panics
//! Every function panics if an index is out of range of a slice it reads. Functions that
//! divide by the total mass panic if the body is empty or its total mass is not positive:
//! both are programming errors, not physical outcomes.

use std::ops::Range;

/// A set of point indices forming one body (or any group of points: a contact line, the
/// boundary loop). Implemented for `[u32]`, `[u32; N]`, `Vec<u32>`, `Range<u32>` and
/// `Range<usize>`, so a body can be passed as `&lattice.boundary`, `&idx[..]` or
/// `&(0..n)`.
pub trait PointIndices {
    /// The global point indices, in order.
    fn indices(&self) -> impl Iterator<Item = usize> + '_;
    /// How many points.
    fn count(&self) -> usize;
}

impl PointIndices for [u32] {
    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.iter().map(|&i| i as usize)
    }
    fn count(&self) -> usize {
        self.len()
    }
}

impl<const N: usize> PointIndices for [u32; N] {
    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.iter().map(|&i| i as usize)
    }
    fn count(&self) -> usize {
        N
    }
}

impl PointIndices for Vec<u32> {
    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.iter().map(|&i| i as usize)
    }
    fn count(&self) -> usize {
        self.len()
    }
}

impl PointIndices for Range<u32> {
    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        (self.start as usize)..(self.end as usize)
    }
    fn count(&self) -> usize {
        self.len()
    }
}

impl PointIndices for Range<usize> {
    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.clone()
    }
    fn count(&self) -> usize {
        self.len()
    }
}

/// Total mass M = Σ m_i of the body, in m.
pub fn total_mass<I: PointIndices + ?Sized>(mass: &[f64], idx: &I) -> f64 {
    idx.indices().map(|i| mass[i]).sum()
}

/// Mass-weighted mean of a per-point 2-vector field (positions or velocities).
fn weighted_mean<I: PointIndices + ?Sized>(a: &[f64], b: &[f64], mass: &[f64], idx: &I) -> [f64; 2] {
    let (mut m, mut sa, mut sb) = (0.0, 0.0, 0.0);
    for i in idx.indices() {
        m += mass[i];
        sa += mass[i] * a[i];
        sb += mass[i] * b[i];
    }
    assert!(m > 0.0, "body has no points or non-positive total mass ({m})");
    [sa / m, sb / m]
}

/// Centre of mass R = Σ m_i r_i / M, in R.
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn centre_of_mass<I: PointIndices + ?Sized>(x: &[f64], y: &[f64], mass: &[f64], idx: &I) -> [f64; 2] {
    weighted_mean(x, y, mass, idx)
}

/// Centre-of-mass velocity V = Σ m_i v_i / M, in c.
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn com_velocity<I: PointIndices + ?Sized>(vx: &[f64], vy: &[f64], mass: &[f64], idx: &I) -> [f64; 2] {
    weighted_mean(vx, vy, mass, idx)
}

/// Angular momentum about the centre of mass (z component, counter-clockwise positive),
/// L = Σ m_i [(x_i − X)(v_y,i − V_y) − (y_i − Y)(v_x,i − V_x)], in m R c.
///
/// Relative velocities are used; the result is the same as with absolute velocities
/// (Σ m_i (r_i − R) = 0) but loses less precision when the body translates fast.
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn angular_momentum<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    idx: &I,
) -> f64 {
    BodyKinematics::of(x, y, vx, vy, mass, idx).angular_momentum
}

/// Moment of inertia about the centre of mass, I = Σ m_i |r_i − R|², in m R².
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn moment_of_inertia<I: PointIndices + ?Sized>(x: &[f64], y: &[f64], mass: &[f64], idx: &I) -> f64 {
    let [cx, cy] = centre_of_mass(x, y, mass, idx);
    idx.indices()
        .map(|i| {
            let (dx, dy) = (x[i] - cx, y[i] - cy);
            mass[i] * (dx * dx + dy * dy)
        })
        .sum()
}

/// Angular velocity ω = L / I about the centre of mass, in rad per (R/c),
/// counter-clockwise positive.
///
/// A deforming body has no single angular velocity; this is the rigid-body ω of the
/// body, i.e. the ω of the rigid motion V + ω ẑ × (r − R) closest to the actual velocity
/// field in the kinetic-energy norm (it minimises Σ m_i |v_i − V − ω ẑ × (r_i − R)|²).
/// For a rigidly rotating body it is the exact angular velocity.
///
/// Returns 0 when I = 0 (a single point, or all points at one place), where L = 0 too.
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn angular_velocity<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    idx: &I,
) -> f64 {
    BodyKinematics::of(x, y, vx, vy, mass, idx).omega()
}

/// Everything rigid about a body at one instant, computed in two passes over its points.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BodyKinematics {
    /// Total mass M, in m.
    pub mass: f64,
    /// Centre of mass, in R.
    pub com: [f64; 2],
    /// Centre-of-mass velocity, in c.
    pub v_com: [f64; 2],
    /// Angular momentum about the centre of mass (z, counter-clockwise positive), in m R c.
    pub angular_momentum: f64,
    /// Moment of inertia about the centre of mass, in m R².
    pub inertia: f64,
}

impl BodyKinematics {
    /// Measures a body.
    ///
    /// # Panics
    /// If the body is empty or its total mass is not positive.
    pub fn of<I: PointIndices + ?Sized>(x: &[f64], y: &[f64], vx: &[f64], vy: &[f64], mass: &[f64], idx: &I) -> Self {
        let (mut m, mut sx, mut sy, mut svx, mut svy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in idx.indices() {
            let mi = mass[i];
            m += mi;
            sx += mi * x[i];
            sy += mi * y[i];
            svx += mi * vx[i];
            svy += mi * vy[i];
        }
        assert!(m > 0.0, "body has no points or non-positive total mass ({m})");
        let com = [sx / m, sy / m];
        let v_com = [svx / m, svy / m];
        let (mut l, mut inertia) = (0.0, 0.0);
        for i in idx.indices() {
            let (dx, dy) = (x[i] - com[0], y[i] - com[1]);
            let (ux, uy) = (vx[i] - v_com[0], vy[i] - v_com[1]);
            l += mass[i] * (dx * uy - dy * ux);
            inertia += mass[i] * (dx * dx + dy * dy);
        }
        Self { mass: m, com, v_com, angular_momentum: l, inertia }
    }

    /// Rigid-body angular velocity ω = L / I (see [`angular_velocity`]), in rad per (R/c);
    /// 0 when I = 0.
    pub fn omega(&self) -> f64 {
        if self.inertia > 0.0 {
            self.angular_momentum / self.inertia
        } else {
            0.0
        }
    }

    /// Translational kinetic energy ½ M |V|², in m c².
    pub fn translational_energy(&self) -> f64 {
        0.5 * self.mass * (self.v_com[0] * self.v_com[0] + self.v_com[1] * self.v_com[1])
    }

    /// Rotational kinetic energy L² / (2I), in m c²; 0 when I = 0.
    pub fn rotational_energy(&self) -> f64 {
        if self.inertia > 0.0 {
            0.5 * self.angular_momentum * self.angular_momentum / self.inertia
        } else {
            0.0
        }
    }
}

/// Total kinetic energy Σ ½ m_i |v_i|², in m c².
pub fn kinetic_energy<I: PointIndices + ?Sized>(vx: &[f64], vy: &[f64], mass: &[f64], idx: &I) -> f64 {
    idx.indices().map(|i| 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i])).sum()
}

/// The kinetic energy of a body split into its rigid and internal parts, all in m c².
/// `translational + rotational + internal_kinetic` equals the total kinetic energy up to
/// rounding.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EnergySplit {
    /// Translational energy of the centre of mass, ½ M |V|².
    pub translational: f64,
    /// Rotational energy of the rigid-body rotation about the centre of mass, L² / (2I).
    pub rotational: f64,
    /// Kinetic energy of the internal motion: what is left after the rigid motion,
    /// Σ ½ m_i |v_i − V − ω ẑ × (r_i − R)|² with ω = L / I. Never negative.
    pub internal_kinetic: f64,
}

impl EnergySplit {
    /// Total kinetic energy (sum of the three parts), in m c².
    pub fn total(&self) -> f64 {
        self.translational + self.rotational + self.internal_kinetic
    }

    /// Internal energy = internal kinetic energy + `elastic` (the elastic energy of the
    /// body's springs, computed by the caller, in m c²). After separation from the wall
    /// this is the energy stored in the vibrations: the energy lost by the rigid motion.
    pub fn internal(&self, elastic: f64) -> f64 {
        self.internal_kinetic + elastic
    }
}

/// Splits the kinetic energy of a body into translational (½ M V²), rotational (L²/2I)
/// and internal parts (see [`EnergySplit`]).
///
/// The internal part is summed directly from the velocities relative to the rigid
/// motion, not obtained as a difference, so it is non-negative and is exactly zero for a
/// rigid translation (Σ ½ m|u − ω ẑ×ρ|² = Σ ½ m u² − L²/2I is an identity with
/// u = v − V, ρ = r − R).
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn kinetic_split<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    idx: &I,
) -> EnergySplit {
    let k = BodyKinematics::of(x, y, vx, vy, mass, idx);
    let w = k.omega();
    let mut internal = 0.0;
    for i in idx.indices() {
        let (dx, dy) = (x[i] - k.com[0], y[i] - k.com[1]);
        // u − ω ẑ × ρ, with ẑ × (dx, dy) = (−dy, dx).
        let ux = vx[i] - k.v_com[0] + w * dy;
        let uy = vy[i] - k.v_com[1] - w * dx;
        internal += 0.5 * mass[i] * (ux * ux + uy * uy);
    }
    EnergySplit {
        translational: k.translational_energy(),
        rotational: k.rotational_energy(),
        internal_kinetic: internal,
    }
}

/// Internal energy of a body = internal kinetic energy (see [`EnergySplit`]) + `elastic`,
/// the elastic energy of its springs passed by the caller, all in m c².
///
/// Measured after separation from the wall, this is the energy transferred from the
/// rigid motion into vibrations by the collision.
///
/// # Panics
/// If the body is empty or its total mass is not positive.
pub fn internal_energy<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    idx: &I,
    elastic: f64,
) -> f64 {
    kinetic_split(x, y, vx, vy, mass, idx).internal(elastic)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A small irregular cloud of points with unequal masses.
    fn cloud() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let x = vec![0.1, 0.9, -0.4, 0.3, -0.7, 0.55];
        let y = vec![0.2, -0.3, 0.8, -0.6, -0.1, 0.45];
        let m = vec![1.0, 2.0, 0.5, 1.5, 1.0, 0.75];
        (x, y, m)
    }

    /// Rigid velocity field V + ω ẑ × (r − c) about centre c.
    fn rigid(x: &[f64], y: &[f64], c: [f64; 2], v: [f64; 2], w: f64) -> (Vec<f64>, Vec<f64>) {
        let vx = x.iter().zip(y).map(|(_, &yi)| v[0] - w * (yi - c[1])).collect();
        let vy = x.iter().zip(y).map(|(&xi, _)| v[1] + w * (xi - c[0])).collect();
        (vx, vy)
    }

    #[test]
    fn index_sets_agree() {
        let (x, y, m) = cloud();
        let v: Vec<u32> = (0..6).collect();
        let a = centre_of_mass(&x, &y, &m, &v);
        assert_eq!(a, centre_of_mass(&x, &y, &m, &v[..]));
        assert_eq!(a, centre_of_mass(&x, &y, &m, &(0u32..6)));
        assert_eq!(a, centre_of_mass(&x, &y, &m, &(0usize..6)));
        assert_eq!(a, centre_of_mass(&x, &y, &m, &[0u32, 1, 2, 3, 4, 5]));
        assert_eq!(total_mass(&m, &(2usize..4)), 2.0);
    }

    #[test]
    fn rigid_rotation_gives_omega_exactly() {
        let (x, y, m) = cloud();
        let c = centre_of_mass(&x, &y, &m, &(0usize..6));
        let (vx, vy) = rigid(&x, &y, c, [0.0, 0.0], 0.37);
        let w = angular_velocity(&x, &y, &vx, &vy, &m, &(0usize..6));
        assert!((w - 0.37).abs() < 1e-15, "omega = {w}");
        let s = kinetic_split(&x, &y, &vx, &vy, &m, &(0usize..6));
        assert!(s.internal_kinetic < 1e-30 * s.rotational.max(1.0) + 1e-30);
        assert!(s.translational < 1e-30);
    }

    #[test]
    fn rigid_translation_has_zero_internal_energy() {
        let (x, y, m) = cloud();
        let vx = vec![0.1; 6];
        let vy = vec![-0.25; 6];
        let s = kinetic_split(&x, &y, &vx, &vy, &m, &(0usize..6));
        assert!(s.internal_kinetic.abs() < 1e-32, "{s:?}");
        assert!(s.rotational.abs() < 1e-32, "{s:?}");
        let ke = kinetic_energy(&vx, &vy, &m, &(0usize..6));
        assert!((s.translational - ke).abs() < 1e-15 * ke);
        assert_eq!(internal_energy(&x, &y, &vx, &vy, &m, &(0usize..6), 0.125), s.internal_kinetic + 0.125);
    }

    #[test]
    fn single_point_has_no_rotation() {
        let k = BodyKinematics::of(&[1.0], &[2.0], &[0.3], &[0.4], &[2.0], &[0u32]);
        assert_eq!(k.inertia, 0.0);
        assert_eq!(k.omega(), 0.0);
        assert_eq!(k.rotational_energy(), 0.0);
        assert!((k.translational_energy() - 0.25).abs() < 1e-15);
    }

    #[test]
    #[should_panic(expected = "no points")]
    fn empty_body_panics() {
        let _ = centre_of_mass(&[0.0], &[0.0], &[1.0], &(0usize..0));
    }

    proptest! {
        // A fixed seed: the same cases on every run and thread count.
        #![proptest_config(ProptestConfig { rng_seed: proptest::test_runner::RngSeed::Fixed(20041), ..ProptestConfig::with_cases(256) })]
        /// Any rigid motion of any cloud: ω is recovered, the internal energy vanishes,
        /// and V and L match the field that was imposed.
        #[test]
        fn rigid_motion_is_recovered(
            pts in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0, 0.5f64..2.0), 3..40),
            v in (-1.0f64..1.0, -1.0f64..1.0),
            w in -2.0f64..2.0,
        ) {
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            let m: Vec<f64> = pts.iter().map(|p| p.2).collect();
            let n = x.len();
            let c = centre_of_mass(&x, &y, &m, &(0..n));
            let (vx, vy) = rigid(&x, &y, c, [v.0, v.1], w);
            let k = BodyKinematics::of(&x, &y, &vx, &vy, &m, &(0..n));
            prop_assume!(k.inertia > 1e-3);
            prop_assert!((k.omega() - w).abs() < 1e-12);
            prop_assert!((k.v_com[0] - v.0).abs() < 1e-14 && (k.v_com[1] - v.1).abs() < 1e-14);
            let s = kinetic_split(&x, &y, &vx, &vy, &m, &(0..n));
            let ke = kinetic_energy(&vx, &vy, &m, &(0..n));
            prop_assert!(s.internal_kinetic <= 1e-24 * (1.0 + ke));
            prop_assert!((s.total() - ke).abs() <= 1e-12 * (1.0 + ke));
        }

        /// For an arbitrary velocity field the three parts add up to the total kinetic
        /// energy and each is non-negative.
        #[test]
        fn split_adds_up(
            pts in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, 0.5f64..2.0), 2..40),
        ) {
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            let vx: Vec<f64> = pts.iter().map(|p| p.2).collect();
            let vy: Vec<f64> = pts.iter().map(|p| p.3).collect();
            let m: Vec<f64> = pts.iter().map(|p| p.4).collect();
            let n = x.len();
            let s = kinetic_split(&x, &y, &vx, &vy, &m, &(0..n));
            let ke = kinetic_energy(&vx, &vy, &m, &(0..n));
            prop_assert!(s.translational >= 0.0 && s.rotational >= 0.0 && s.internal_kinetic >= 0.0);
            prop_assert!((s.total() - ke).abs() <= 1e-12 * (1.0 + ke));
        }
    }
}
