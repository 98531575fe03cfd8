//! Coefficients of restitution e (Eq. 1.1) and β (Eq. 1.2), the friction ratio μ from the
//! impulse (Ch. 5.2), the contact-point velocity (App. A, Eq. A.3; App. B.1) and the
//! impulse itself.
//!
//! # Sign conventions
//! * `normal` n is the unit normal of the contact plane pointing from the other body (the
//!   wall) towards the disk, as in Eq. A.1, n = (r₁ − r₂)/|r₁ − r₂| with the disk as body 1.
//!   For a disk above a horizontal wall n = (0, 1).
//! * The tangent is t = (n_y, −n_x): n turned clockwise by 90°, so that (t, n) is
//!   right-handed; for n = (0, 1), t = (1, 0) (the +x direction).
//! * Angular velocities are counter-clockwise positive (ω ẑ, ẑ out of the plane).
//! * Before impact the disk approaches: v_n = v·n < 0. A disk moving to +x has v_t > 0.
//!
//! With these conventions the contact point C of a disk of radius R lies at
//! r_C = r_com − R n, and its rigid-body velocity is (Eq. A.3 with body 2 at rest)
//! v^(c) = v + ω ẑ × (−R n) = v − R ω ẑ × n, whose tangential part for the horizontal
//! wall is v_t^(c) = v_x + ω R. A disk rolling without slip to the right has v_x = −ω R
//! (ω < 0, clockwise) and v_t^(c) = 0.
//!
//! Units: speeds in c, lengths in R, angular velocities in rad per (R/c), masses in m,
//! impulses in m c, forces in m c²/R, time in R/c.

/// Unit vector along `n`, or `None` when `n` is zero or not finite.
fn unit(n: [f64; 2]) -> Option<[f64; 2]> {
    let len = n[0].hypot(n[1]);
    (len > 0.0 && len.is_finite()).then(|| [n[0] / len, n[1] / len])
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Tangent t = (n_y, −n_x) belonging to the normal `n` (see the module's sign conventions).
pub fn tangent(n: [f64; 2]) -> [f64; 2] {
    [n[1], -n[0]]
}

/// −a/b when both are finite and b ≠ 0.
fn neg_ratio(a: f64, b: f64) -> Option<f64> {
    let r = -a / b;
    (b != 0.0 && r.is_finite()).then_some(r)
}

/// Rigid-body velocity of a material point at `r_c` of a body whose centre of mass
/// `r_com` moves with `v_com` while it turns with angular velocity `omega`
/// (counter-clockwise positive):
///
/// v_c = v_com + ω ẑ × (r_c − r_com) = v_com + ω (−(y_c − Y), x_c − X).
///
/// For a deforming body pass ω = L/I ([`crate::measure::angular_velocity`]). Speeds in
/// c, positions in R, ω in rad per (R/c).
pub fn rigid_point_velocity(v_com: [f64; 2], omega: f64, r_com: [f64; 2], r_c: [f64; 2]) -> [f64; 2] {
    let (dx, dy) = (r_c[0] - r_com[0], r_c[1] - r_com[1]);
    [v_com[0] - omega * dy, v_com[1] + omega * dx]
}

/// Rigid-body velocity of the contact point C of a disk of radius `radius` (in R) touching
/// a plane of unit normal `normal` (pointing towards the disk), r_C = r_com − R n
/// (App. B.1: (r_x, r_z) = (0, −R) from the centre of mass):
///
/// v^(c) = v_com + ω ẑ × (−R n)     (Eq. A.3 with the wall at rest).
///
/// For the horizontal wall, n = (0, 1): v^(c) = (v_x + ω R, v_y). `normal` need not be
/// normalised; a zero normal gives NaN.
pub fn contact_point_velocity(v_com: [f64; 2], omega: f64, radius: f64, normal: [f64; 2]) -> [f64; 2] {
    let n = unit(normal).unwrap_or([f64::NAN; 2]);
    rigid_point_velocity(v_com, omega, [0.0, 0.0], [-radius * n[0], -radius * n[1]])
}

/// Plain (unweighted) mean of the velocities of a set of points, in c, or `None` for an
/// empty set.
///
/// App. B.1 treats the contact as a point although "they contact each other on a line in
/// practice", and "average\[s\] all positions of particles on the contact line to define
/// the position of the contact point C". This is the matching average of the velocities
/// of the points on the contact line (e.g. the disk points with an active surface
/// contact), usable during contact, when the rigid-body formula of
/// [`contact_point_velocity`] is not meaningful for a deforming body. The mean is not
/// mass-weighted: the points of the dissertation's lattices all have the mass m.
pub fn mean_velocity<I: super::PointIndices + ?Sized>(vx: &[f64], vy: &[f64], idx: &I) -> Option<[f64; 2]> {
    mean_pair(vx, vy, idx)
}

/// Plain mean of the positions of a set of points, in R, or `None` for an empty set: the
/// contact point C of App. B.1 when `idx` is the contact line. It can be passed as `r_c`
/// to [`rigid_point_velocity`].
pub fn mean_position<I: super::PointIndices + ?Sized>(x: &[f64], y: &[f64], idx: &I) -> Option<[f64; 2]> {
    mean_pair(x, y, idx)
}

fn mean_pair<I: super::PointIndices + ?Sized>(a: &[f64], b: &[f64], idx: &I) -> Option<[f64; 2]> {
    let (mut n, mut sa, mut sb) = (0usize, 0.0, 0.0);
    for i in idx.indices() {
        n += 1;
        sa += a[i];
        sb += b[i];
    }
    (n > 0).then(|| [sa / n as f64, sb / n as f64])
}

/// Friction ratio from an impulse (Ch. 5.2): μ = |J·t| / |J·n|, with `normal` n (need not
/// be normalised) and t = (n_y, −n_x). Dimensionless.
///
/// Returns `None` when J·n = 0 (no normal impulse: μ undefined), when the normal is zero,
/// or when any input is not finite.
pub fn mu(impulse: [f64; 2], normal: [f64; 2]) -> Option<f64> {
    let n = unit(normal)?;
    let jn = dot(impulse, n).abs();
    let jt = dot(impulse, tangent(n)).abs();
    let r = jt / jn;
    (jn > 0.0 && r.is_finite()).then_some(r)
}

/// Impulse from the momentum change, J = M (v_after − v_before), in m c, with M the total
/// mass of the body in m and the velocities of its centre of mass in c. Ch. 5.2 writes
/// J = m(v(t_f) − v(0)).
pub fn impulse_from_momentum(total_mass: f64, v_before: [f64; 2], v_after: [f64; 2]) -> [f64; 2] {
    [total_mass * (v_after[0] - v_before[0]), total_mass * (v_after[1] - v_before[1])]
}

/// Accumulates the impulse J = ∫ F dt of a force time series, in m c (force in m c²/R,
/// time in R/c).
///
/// [`Impulse::add`] uses the rectangle rule J += F Δt with the force the integrator used
/// for that step. For a pulse that starts and ends at (practically) zero force, summing
/// F_k Δt over uniform steps equals the trapezoid rule exactly (the two differ only by
/// ½Δt (F_first + F_last)), so the error is O(Δt²) over the pulse. With a multi-stage
/// integrator (RK4), the force at the start of each step is not the integrator's own
/// average force: the momentum change [`impulse_from_momentum`] is then the exact
/// reference, and this accumulator is a cross-check of it.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Impulse {
    /// Accumulated impulse, in m c.
    pub j: [f64; 2],
    /// Accumulated time, in R/c.
    pub elapsed: f64,
}

impl Impulse {
    /// A zero impulse.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds F Δt: `force` in m c²/R held over a step `dt` in R/c (rectangle rule).
    pub fn add(&mut self, force: [f64; 2], dt: f64) {
        self.j[0] += force[0] * dt;
        self.j[1] += force[1] * dt;
        self.elapsed += dt;
    }

    /// The accumulated impulse, in m c.
    pub fn value(&self) -> [f64; 2] {
        self.j
    }

    /// μ = |J·t|/|J·n| of the accumulated impulse (see [`mu`]).
    pub fn mu(&self, normal: [f64; 2]) -> Option<f64> {
        mu(self.j, normal)
    }
}

/// The state of a disk just before and just after one collision, from which e, β and μ
/// are computed.
///
/// Velocities are those of the disk's centre of mass relative to the other body (for the
/// walls of the dissertation, which are at rest, simply the disk's COM velocity), in c.
/// Angular velocities are the rigid-body ω = L/I, counter-clockwise positive, in rad per
/// (R/c). See the module docs for the sign conventions of `normal` and the tangent.
///
/// ```
/// use restitution::measure::Collision;
/// // Released at 0.1c towards the wall at 45°, no spin; rebounds at 0.08c normal speed
/// // with a backspin that reverses the contact point's sliding.
/// let c = Collision {
///     v_before: [0.0707, -0.0707],
///     v_after: [0.03, 0.08],
///     omega_before: 0.0,
///     omega_after: -0.06,
///     radius: 1.0,
///     normal: [0.0, 1.0],
/// };
/// assert!((c.e().unwrap() - 0.08 / 0.0707).abs() < 1e-12);
/// // v_t^(c)' = v_x + ωR = 0.03 − 0.06 = −0.03, so β = 0.03/0.0707 > 0.
/// assert!((c.beta().unwrap() - 0.03 / 0.0707).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Collision {
    /// COM velocity before the collision (at release, v(0)), in c.
    pub v_before: [f64; 2],
    /// COM velocity after separation (v(t_f)), in c.
    pub v_after: [f64; 2],
    /// Angular velocity before the collision, in rad per (R/c).
    pub omega_before: f64,
    /// Angular velocity after separation, in rad per (R/c).
    pub omega_after: f64,
    /// Disk radius, in R (1 for the dissertation's disks); the contact point is at
    /// r_com − radius · n.
    pub radius: f64,
    /// Normal of the contact plane pointing towards the disk ((0, 1) for a disk above a
    /// horizontal wall). Need not be normalised; a zero normal makes every ratio `None`.
    pub normal: [f64; 2],
}

impl Collision {
    /// Normal COM velocity before, v_n = v(0)·n, in c (negative when approaching).
    pub fn v_n_before(&self) -> Option<f64> {
        Some(dot(self.v_before, unit(self.normal)?))
    }

    /// Normal COM velocity after, v'_n = v(t_f)·n, in c.
    pub fn v_n_after(&self) -> Option<f64> {
        Some(dot(self.v_after, unit(self.normal)?))
    }

    /// Contact-point velocity before, v^(c) = v + ω ẑ × (−R n) (Eq. A.3), in c.
    pub fn contact_velocity_before(&self) -> [f64; 2] {
        contact_point_velocity(self.v_before, self.omega_before, self.radius, self.normal)
    }

    /// Contact-point velocity after, v^(c)' (Eq. A.3), in c.
    pub fn contact_velocity_after(&self) -> [f64; 2] {
        contact_point_velocity(self.v_after, self.omega_after, self.radius, self.normal)
    }

    /// Tangential contact-point velocity before, v_t^(c) = v^(c)·t, in c; v_x + ωR for
    /// the horizontal wall.
    pub fn v_t_contact_before(&self) -> Option<f64> {
        Some(dot(self.contact_velocity_before(), tangent(unit(self.normal)?)))
    }

    /// Tangential contact-point velocity after, v_t^(c)' = v^(c)'·t, in c.
    pub fn v_t_contact_after(&self) -> Option<f64> {
        Some(dot(self.contact_velocity_after(), tangent(unit(self.normal)?)))
    }

    /// Normal coefficient of restitution, Eq. 1.1 (and Ch. 4, Ch. 5.2):
    /// e = −v'_n / v_n, the normal COM velocities after and before.
    ///
    /// Returns `None` when v_n = 0 (no normal approach: e undefined), when the normal is
    /// zero, or when the ratio is not finite. No sign check is made: a disk that was not
    /// approaching (v_n > 0) gives a negative e.
    pub fn e(&self) -> Option<f64> {
        neg_ratio(self.v_n_after()?, self.v_n_before()?)
    }

    /// Tangential coefficient of restitution, Eq. 1.2 (as written in Ch. 4):
    /// β = −v_t^(c)' / v_t^(c), the tangential velocities of the contact point after and
    /// before (see [`Collision::contact_velocity_before`]).
    ///
    /// β = −1 for a perfectly smooth contact (v_t^(c) unchanged), β = 0 when the contact
    /// point ends at rest (rolling), β > 0 when its tangential velocity reverses.
    /// Independent of the orientation chosen for t.
    ///
    /// Returns `None` when v_t^(c) = 0 (no tangential slip before: β undefined), when the
    /// normal is zero, or when the ratio is not finite.
    pub fn beta(&self) -> Option<f64> {
        neg_ratio(self.v_t_contact_after()?, self.v_t_contact_before()?)
    }

    /// Friction ratio from the COM velocity change (Ch. 5.2): μ = |J·t|/|J·n| with
    /// J = M (v(t_f) − v(0)); the mass cancels. `None` when J·n = 0 (see [`mu`]).
    pub fn mu(&self) -> Option<f64> {
        mu(impulse_from_momentum(1.0, self.v_before, self.v_after), self.normal)
    }

    /// Ψ₁ = −(v(0)·t)/(v(0)·n) = tan γ (Ch. 5.2), from the COM velocity before; `None`
    /// when v(0)·n = 0. For a disk released without spin this equals the tangent of the
    /// angle between −n and the contact-point velocity used by App. A.
    pub fn psi1(&self) -> Option<f64> {
        let n = unit(self.normal)?;
        neg_ratio(dot(self.v_before, tangent(n)), dot(self.v_before, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const N: [f64; 2] = [0.0, 1.0];

    fn bounce(v0: [f64; 2], v1: [f64; 2], w0: f64, w1: f64) -> Collision {
        Collision { v_before: v0, v_after: v1, omega_before: w0, omega_after: w1, radius: 1.0, normal: N }
    }

    #[test]
    fn straight_back_at_half_speed_gives_e_half() {
        let c = bounce([0.0, -0.1], [0.0, 0.05], 0.0, 0.0);
        assert!((c.e().unwrap() - 0.5).abs() < 1e-15);
        assert_eq!(c.beta(), None, "no tangential motion: beta undefined");
        assert_eq!(c.mu(), Some(0.0));
    }

    #[test]
    fn e_undefined_without_normal_velocity() {
        assert_eq!(bounce([0.1, 0.0], [0.1, 0.0], 0.0, 0.0).e(), None);
        let mut c = bounce([0.0, -0.1], [0.0, 0.05], 0.0, 0.0);
        c.normal = [0.0, 0.0];
        assert_eq!(c.e(), None);
        assert_eq!(c.beta(), None);
    }

    #[test]
    fn beta_signs() {
        // Smooth wall: tangential velocity unchanged, no spin.
        assert!((bounce([0.1, -0.1], [0.1, 0.08], 0.0, 0.0).beta().unwrap() + 1.0).abs() < 1e-15);
        // Contact point reverses: slid to +x, leaves with backspin making v_x + ωR < 0.
        let b = bounce([0.1, -0.1], [0.02, 0.08], 0.0, -0.07).beta().unwrap();
        assert!(b > 0.0 && (b - 0.5).abs() < 1e-14, "beta = {b}");
        // Ends rolling: v_x = −ωR.
        let r = bounce([0.1, -0.1], [0.06, 0.08], 0.0, -0.06).beta().unwrap();
        assert!(r.abs() < 1e-15);
    }

    #[test]
    fn rolling_disk_has_resting_contact_point() {
        // Rolling to +x: ω < 0 (clockwise), v_x = −ωR.
        let (r, w) = (1.5, -0.2);
        let vc = contact_point_velocity([-w * r, 0.0], w, r, N);
        assert!(vc[0].abs() < 1e-16 && vc[1].abs() < 1e-16, "{vc:?}");
        // Tangential part of a spinning disk at rest above the wall: v_t^(c) = ωR.
        let vc = contact_point_velocity([0.0, 0.0], 0.3, 1.0, N);
        assert!((vc[0] - 0.3).abs() < 1e-16);
    }

    #[test]
    fn mean_of_contact_line() {
        let vx = [1.0, 2.0, 3.0, 10.0];
        let vy = [0.0, -1.0, -2.0, 10.0];
        assert_eq!(mean_velocity(&vx, &vy, &[0u32, 1, 2]), Some([2.0, -1.0]));
        assert_eq!(mean_position(&vx, &vy, &(0usize..0)), None);
    }

    #[test]
    fn impulse_accumulator() {
        let mut j = Impulse::new();
        for _ in 0..10 {
            j.add([0.1, 1.0], 0.5);
        }
        assert!((j.value()[0] - 0.5).abs() < 1e-14 && (j.value()[1] - 5.0).abs() < 1e-14);
        assert!((j.elapsed - 5.0).abs() < 1e-14);
        assert!((j.mu(N).unwrap() - 0.1).abs() < 1e-14);
        assert_eq!(mu([1.0, 0.0], N), None);
        assert_eq!(impulse_from_momentum(2.0, [0.1, -0.1], [0.05, 0.09]), [2.0 * (0.05 - 0.1), 2.0 * (0.09 + 0.1)]);
    }

    #[test]
    fn psi1_is_tan_gamma() {
        let g: f64 = 0.6;
        let c = bounce([g.sin(), -g.cos()], [0.0, 1.0], 0.0, 0.0);
        assert!((c.psi1().unwrap() - g.tan()).abs() < 1e-14);
    }

    proptest! {
        // A fixed seed: the same cases on every run and thread count.
        #![proptest_config(ProptestConfig { rng_seed: proptest::test_runner::RngSeed::Fixed(20041), ..ProptestConfig::with_cases(256) })]
        /// The contact-point velocity of the disk above the wall agrees with Eq. A.3,
        /// v^(c) = v₁ − R ω₁ ẑ × n, for any normal orientation.
        #[test]
        fn contact_velocity_matches_a3(
            vx in -1.0f64..1.0, vy in -1.0f64..1.0, w in -1.0f64..1.0, r in 0.1f64..3.0, phi in 0.0f64..6.3,
        ) {
            let n = [phi.cos(), phi.sin()];
            let vc = contact_point_velocity([vx, vy], w, r, n);
            // ẑ × n = (−n_y, n_x)
            let a3 = [vx + r * w * n[1], vy - r * w * n[0]];
            prop_assert!((vc[0] - a3[0]).abs() < 1e-14 && (vc[1] - a3[1]).abs() < 1e-14);
        }

        /// e, β and μ do not depend on the frame: rotating every vector and the normal by
        /// the same angle leaves them unchanged (ω is a pseudo-scalar in 2D).
        #[test]
        fn ratios_are_frame_invariant(
            v0 in (-1.0f64..1.0, -1.0f64..-0.05), v1 in (-1.0f64..1.0, 0.01f64..1.0),
            w1 in -1.0f64..1.0, phi in 0.0f64..6.3,
        ) {
            let (c, s) = (phi.cos(), phi.sin());
            let rot = |v: (f64, f64)| [c * v.0 - s * v.1, s * v.0 + c * v.1];
            let a = bounce([v0.0, v0.1], [v1.0, v1.1], 0.0, w1);
            let b = Collision { v_before: rot(v0), v_after: rot(v1), normal: rot((0.0, 1.0)), ..a };
            prop_assert!((a.e().unwrap() - b.e().unwrap()).abs() < 1e-9 * (1.0 + a.e().unwrap().abs()));
            if let (Some(x), Some(y)) = (a.mu(), b.mu()) {
                prop_assert!((x - y).abs() < 1e-9 * (1.0 + x));
            }
            if v0.0.abs() > 1e-3 {
                let (x, y) = (a.beta().unwrap(), b.beta().unwrap());
                prop_assert!((x - y).abs() < 1e-9 * (1.0 + x.abs()));
            }
        }
    }
}
