//! Initial states: thermal (Maxwellian) internal velocities, the impact velocity, a rigid
//! spin, and deterministic per-sample random-number streams.
//!
//! Ch. 2.1.3: "In model A, we prepare the Maxwellian for the initial velocity
//! distribution of mass points, where the positions of all mass points are located at
//! their equilibrium positions. From the variance of the Maxwellian we can introduce the
//! temperature as a parameter." [`maxwellian`] draws that state; the impact velocity is
//! then added with [`set_translation`] (e.g. of [`oblique_velocity`], Ch. 4/5) and a spin
//! with [`set_rotation`].
//!
//! Units: lengths in R, speeds in c, masses in the point mass m, angular velocity in rad
//! per (R/c), temperature in m c² with k_B = 1 (so a point of mass m_i has thermal speed
//! √(T/m_i) per component).

use crate::error::ParamError;
use crate::measure::{BodyKinematics, PointIndices};
use rand_distr::{Distribution, StandardNormal};

/// Which rigid-body momenta are removed from a thermal sample, and so how many degrees of
/// freedom the sample has: 2N (none), 2N − 2 (linear momentum) or 2N − 3 (linear and
/// angular momentum) for a body of N points in 2D.
#[derive(Clone, Copy, Debug)]
pub enum MomentumRemoval<'a> {
    /// Keep the raw sample: 2N degrees of freedom.
    None,
    /// Remove the centre-of-mass velocity: 2N − 2 degrees of freedom.
    Linear,
    /// Remove the centre-of-mass velocity and the angular momentum about the centre of mass
    /// (at the given positions, in R): 2N − 3 degrees of freedom.
    LinearAndAngular {
        /// x positions of all points, in R.
        x: &'a [f64],
        /// y positions of all points, in R.
        y: &'a [f64],
    },
}

impl MomentumRemoval<'_> {
    /// Number of degrees of freedom removed: 0, 2 or 3.
    pub fn dof_removed(&self) -> usize {
        match self {
            Self::None => 0,
            Self::Linear => 2,
            Self::LinearAndAngular { .. } => 3,
        }
    }
}

fn check_temperature(temperature: f64) -> Result<(), ParamError> {
    if temperature.is_finite() && temperature >= 0.0 {
        Ok(())
    } else {
        Err(ParamError::new("temperature", format!("must be finite and >= 0 (in m c^2), got {temperature}")))
    }
}

/// Draws a Maxwellian (Gibbs) sample of the velocities of the points `idx` at temperature
/// `temperature` (m c², k_B = 1): each component of each point's velocity is drawn from
/// Normal(0, √(T/m_i)), overwriting `vx[i]`, `vy[i]`; then the momenta selected by
/// `removal` are removed (see [`MomentumRemoval`]), so that the body neither drifts nor
/// spins.
///
/// The sample is not rescaled to the exact temperature: it is one draw of the canonical
/// ensemble, whose [`measured_temperature`] fluctuates about T with relative standard
/// deviation √(2/dof) (dof = 2N − 2 or 2N − 3), as the independent samples of Ch. 2.2.2
/// do. T = 0 gives all velocities zero (Ch. 2.2.1, "no internal motion").
///
/// Call this first, then add the impact velocity ([`set_translation`]) and any spin
/// ([`set_rotation`]). Positions are not touched: they stay at equilibrium as in
/// Ch. 2.1.3.
///
/// # Errors
/// A [`ParamError`] naming `temperature` if T is negative or not finite, or `mass` if a
/// mass of the body is not finite and positive. Nothing is written on error.
///
/// # Panics
/// If an index is out of range of a slice, or if the body is empty and `removal` is not
/// [`MomentumRemoval::None`].
pub fn maxwellian<R: rand::Rng + ?Sized, I: PointIndices + ?Sized>(
    rng: &mut R,
    mass: &[f64],
    idx: &I,
    temperature: f64,
    removal: MomentumRemoval<'_>,
    vx: &mut [f64],
    vy: &mut [f64],
) -> Result<(), ParamError> {
    check_temperature(temperature)?;
    if let Some(i) = idx.indices().find(|&i| !(mass[i].is_finite() && mass[i] > 0.0)) {
        return Err(ParamError::new("mass", format!("must be finite and > 0, got mass[{i}] = {}", mass[i])));
    }
    for i in idx.indices() {
        let sigma = (temperature / mass[i]).sqrt();
        let zx: f64 = StandardNormal.sample(rng);
        let zy: f64 = StandardNormal.sample(rng);
        vx[i] = sigma * zx;
        vy[i] = sigma * zy;
    }
    match removal {
        MomentumRemoval::None => {}
        MomentumRemoval::Linear => remove_linear(mass, idx, vx, vy),
        MomentumRemoval::LinearAndAngular { x, y } => {
            remove_linear(mass, idx, vx, vy);
            remove_angular_momentum(x, y, vx, vy, mass, idx);
            // Removing the spin changes V only by round-off; clear that too.
            remove_linear(mass, idx, vx, vy);
        }
    }
    Ok(())
}

fn remove_linear<I: PointIndices + ?Sized>(mass: &[f64], idx: &I, vx: &mut [f64], vy: &mut [f64]) {
    let v = crate::measure::com_velocity(vx, vy, mass, idx);
    set_translation(vx, vy, idx, [-v[0], -v[1]]);
}

/// Temperature of the velocities of the points `idx` by equipartition (k_B = 1, two
/// components per point): T = Σ m_i |u_i|² / dof, in m c², with dof = 2N − `removal`'s
/// [`MomentumRemoval::dof_removed`].
///
/// The velocities u_i are taken relative to the rigid motion that `removal` names: the
/// raw velocities for [`MomentumRemoval::None`], relative to the centre-of-mass velocity
/// for [`MomentumRemoval::Linear`], relative to the rigid motion V + ω ẑ × (r − R) for
/// [`MomentumRemoval::LinearAndAngular`] (so Σ m u² is twice the internal kinetic energy
/// of [`crate::measure::EnergySplit`]). Right after [`maxwellian`] with the same removal
/// this is Σ m_i |v_i|² / dof; it stays correct after an impact velocity or spin is added.
///
/// Returns `None` when dof ≤ 0.
///
/// # Panics
/// If an index is out of range of a slice.
pub fn measured_temperature<I: PointIndices + ?Sized>(
    mass: &[f64],
    vx: &[f64],
    vy: &[f64],
    idx: &I,
    removal: MomentumRemoval<'_>,
) -> Option<f64> {
    let dof = (2 * idx.count()).checked_sub(removal.dof_removed()).filter(|&d| d > 0)?;
    let sum_mv2 = match removal {
        MomentumRemoval::None => 2.0 * crate::measure::kinetic_energy(vx, vy, mass, idx),
        MomentumRemoval::Linear => {
            let v = crate::measure::com_velocity(vx, vy, mass, idx);
            idx.indices().map(|i| mass[i] * ((vx[i] - v[0]).powi(2) + (vy[i] - v[1]).powi(2))).sum()
        }
        MomentumRemoval::LinearAndAngular { x, y } => {
            2.0 * crate::measure::kinetic_split(x, y, vx, vy, mass, idx).internal_kinetic
        }
    };
    Some(sum_mv2 / dof as f64)
}

/// Adds the uniform velocity `v` (in c) to every point of `idx`.
///
/// # Panics
/// If an index is out of range of `vx` or `vy`.
pub fn set_translation<I: PointIndices + ?Sized>(vx: &mut [f64], vy: &mut [f64], idx: &I, v: [f64; 2]) {
    for i in idx.indices() {
        vx[i] += v[0];
        vy[i] += v[1];
    }
}

/// Velocity of a disk released towards a horizontal wall below it (normal n = (0, 1)) at
/// incidence angle `gamma` (radians) measured from the wall normal (Ch. 4, Ch. 5.1):
/// v_t = |v| sin γ along +x and v_n = |v| cos γ towards the wall, i.e.
/// v = (|v| sin γ, −|v| cos γ), in c. γ = 0 is a normal impact; Ψ₁ = tan γ (Ch. 5.2).
pub fn oblique_velocity(speed: f64, gamma: f64) -> [f64; 2] {
    [speed * gamma.sin(), -speed * gamma.cos()]
}

/// Adds the rigid rotation ω ẑ × (r_i − R) (ω = `omega` in rad per (R/c),
/// counter-clockwise positive; R the centre of mass of the points `idx`, from `mass`)
/// to the velocities of the points `idx`. The centre-of-mass velocity is unchanged (up to
/// round-off) and the angular momentum grows by I ω.
///
/// # Panics
/// If an index is out of range of a slice, or if the body is empty or has no mass.
pub fn set_rotation<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &mut [f64],
    vy: &mut [f64],
    mass: &[f64],
    idx: &I,
    omega: f64,
) {
    let c = crate::measure::centre_of_mass(x, y, mass, idx);
    set_rotation_about(x, y, vx, vy, idx, c, omega);
}

/// Removes the angular momentum about the centre of mass of the points `idx` by
/// subtracting the rigid rotation ω ẑ × (r_i − R) with ω = L/I
/// ([`crate::measure::angular_velocity`]); afterwards L = 0 up to round-off and the
/// centre-of-mass velocity is unchanged. Positions in R, velocities in c.
///
/// # Panics
/// If an index is out of range of a slice, or if the body is empty or has no mass.
pub fn remove_angular_momentum<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &mut [f64],
    vy: &mut [f64],
    mass: &[f64],
    idx: &I,
) {
    let k = BodyKinematics::of(x, y, vx, vy, mass, idx);
    set_rotation_about(x, y, vx, vy, idx, k.com, -k.omega());
}

fn set_rotation_about<I: PointIndices + ?Sized>(
    x: &[f64],
    y: &[f64],
    vx: &mut [f64],
    vy: &mut [f64],
    idx: &I,
    c: [f64; 2],
    omega: f64,
) {
    for i in idx.indices() {
        // ω ẑ × (dx, dy) = ω (−dy, dx)
        vx[i] -= omega * (y[i] - c[1]);
        vy[i] += omega * (x[i] - c[0]);
    }
}

/// Seed of sample number `sample` of an ensemble with base seed `base`.
///
/// This is the `sample`-th output of the SplitMix64 generator started at `base`:
/// the state base + (sample + 1)·γ (γ = 0x9E3779B97F4A7C15, odd) passed through the
/// SplitMix64 finaliser. Both steps are bijections, so for one base every sample gets a
/// distinct seed, and the seed depends only on (base, sample): an ensemble run in
/// parallel gives the same samples whatever the thread count or order of execution.
pub fn sample_seed(base: u64, sample: u64) -> u64 {
    const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut z = base.wrapping_add(sample.wrapping_add(1).wrapping_mul(GAMMA));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random-number generator used for samples: xoshiro256++ (`rand::rngs::Xoshiro256PlusPlus`).
///
/// Chosen over `rand::rngs::StdRng` because it is one of rand's *named portable*
/// generators: its output for a given seed is guaranteed not to change between rand
/// versions or platforms, whereas `StdRng` is documented as non-portable ("any future
/// library version may replace the algorithm"), which would silently change every
/// reproduction's samples. (The portable ChaCha generators need rand's `chacha` feature,
/// which the crate does not enable.) Note that the values drawn from it through
/// `rand_distr` (e.g. `StandardNormal`) are only as stable as `rand_distr`'s sampling
/// algorithms, which may change between its major versions.
pub type SampleRng = rand::rngs::Xoshiro256PlusPlus;

/// A generator for the given seed (typically [`sample_seed`]`(base, sample)`), seeded with
/// `SeedableRng::seed_from_u64` (SplitMix64 expansion of the 64-bit seed).
pub fn rng_for(seed: u64) -> SampleRng {
    <SampleRng as rand::SeedableRng>::seed_from_u64(seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{angular_momentum, com_velocity};
    use proptest::prelude::*;

    /// Points on a jittered grid, unit masses except a few heavier ones.
    fn body(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let side = (n as f64).sqrt().ceil() as usize;
        let x = (0..n).map(|k| (k % side) as f64 * 0.05 + 0.01 * (k as f64 * 0.7).sin()).collect();
        let y = (0..n).map(|k| (k / side) as f64 * 0.05 + 0.01 * (k as f64 * 1.3).cos()).collect();
        let m = (0..n).map(|k| if k % 7 == 0 { 2.0 } else { 1.0 }).collect();
        (x, y, m)
    }

    #[test]
    fn temperature_within_four_standard_errors() {
        let n = 2000;
        let (x, y, m) = body(n);
        let t = 1e-4;
        for (seed, removal) in [
            (1, MomentumRemoval::None),
            (2, MomentumRemoval::Linear),
            (3, MomentumRemoval::LinearAndAngular { x: &x, y: &y }),
        ] {
            let (mut vx, mut vy) = (vec![0.0; n], vec![0.0; n]);
            maxwellian(&mut rng_for(sample_seed(7, seed)), &m, &(0..n), t, removal, &mut vx, &mut vy).unwrap();
            let dof = (2 * n - removal.dof_removed()) as f64;
            let tm = measured_temperature(&m, &vx, &vy, &(0..n), removal).unwrap();
            let se = (2.0 / dof).sqrt();
            assert!(((tm - t) / t).abs() < 4.0 * se, "T = {tm} vs {t} (rel. SE {se}), {removal:?}");
            // Right after the draw the velocities are already in the removed frame.
            let raw: f64 = (0..n).map(|i| m[i] * (vx[i] * vx[i] + vy[i] * vy[i])).sum::<f64>() / dof;
            assert!((raw - tm).abs() < 1e-12 * tm);
        }
    }

    #[test]
    fn momenta_removed() {
        let n = 500;
        let (x, y, m) = body(n);
        let (mut vx, mut vy) = (vec![0.0; n], vec![0.0; n]);
        let removal = MomentumRemoval::LinearAndAngular { x: &x, y: &y };
        maxwellian(&mut rng_for(42), &m, &(0..n), 1e-2, removal, &mut vx, &mut vy).unwrap();
        let v = com_velocity(&vx, &vy, &m, &(0..n));
        assert!(v[0].abs() < 1e-14 && v[1].abs() < 1e-14, "{v:?}");
        let l = angular_momentum(&x, &y, &vx, &vy, &m, &(0..n));
        assert!(l.abs() < 1e-13, "L = {l}");
        // Adding the impact velocity and a spin does not change the measured temperature.
        let t0 = measured_temperature(&m, &vx, &vy, &(0..n), removal).unwrap();
        set_translation(&mut vx, &mut vy, &(0..n), oblique_velocity(0.1, 0.3));
        set_rotation(&x, &y, &mut vx, &mut vy, &m, &(0..n), 0.2);
        let t1 = measured_temperature(&m, &vx, &vy, &(0..n), removal).unwrap();
        assert!((t1 - t0).abs() < 1e-10 * t0, "{t0} -> {t1}");
        let v = com_velocity(&vx, &vy, &m, &(0..n));
        let want = oblique_velocity(0.1, 0.3);
        assert!((v[0] - want[0]).abs() < 1e-14 && (v[1] - want[1]).abs() < 1e-14);
    }

    #[test]
    fn only_the_body_is_touched() {
        let (x, y, m) = body(10);
        let (mut vx, mut vy) = (vec![9.0; 10], vec![9.0; 10]);
        maxwellian(&mut rng_for(1), &m, &(2usize..6), 1e-3, MomentumRemoval::Linear, &mut vx, &mut vy).unwrap();
        assert!(vx[..2].iter().chain(&vx[6..]).chain(&vy[..2]).chain(&vy[6..]).all(|&v| v == 9.0));
        assert!(vx[2..6].iter().all(|&v| v != 9.0));
        let _ = (x, y);
    }

    #[test]
    fn zero_temperature_is_at_rest_and_bad_input_is_rejected() {
        let m = vec![1.0; 4];
        let (mut vx, mut vy) = (vec![1.0; 4], vec![1.0; 4]);
        maxwellian(&mut rng_for(1), &m, &(0usize..4), 0.0, MomentumRemoval::Linear, &mut vx, &mut vy).unwrap();
        assert!(vx.iter().chain(&vy).all(|&v| v == 0.0));
        for bad in [-1e-9, f64::NAN, f64::INFINITY] {
            let e = maxwellian(&mut rng_for(1), &m, &(0usize..4), bad, MomentumRemoval::None, &mut vx, &mut vy)
                .unwrap_err();
            assert_eq!(e.name, "temperature");
        }
        let e =
            maxwellian(&mut rng_for(1), &m, &(0usize..4), -1.0, MomentumRemoval::None, &mut vx, &mut vy).unwrap_err();
        assert_eq!(e.to_string(), "invalid parameter `temperature`: must be finite and >= 0 (in m c^2), got -1");
        let e = maxwellian(&mut rng_for(1), &[1.0, 0.0], &(0usize..2), 1.0, MomentumRemoval::None, &mut vx, &mut vy)
            .unwrap_err();
        assert_eq!(e.name, "mass");
        assert_eq!(measured_temperature(&m, &vx, &vy, &[0u32], MomentumRemoval::Linear), None);
    }

    #[test]
    fn oblique_velocity_components() {
        let v = oblique_velocity(0.1, 0.0);
        assert!(v[0] == 0.0 && (v[1] + 0.1).abs() < 1e-17);
        let g: f64 = 1.0;
        let v = oblique_velocity(2.0, g);
        assert!((v[0] - 2.0 * g.sin()).abs() < 1e-15 && (v[1] + 2.0 * g.cos()).abs() < 1e-15);
        assert!((-(v[0]) / v[1] - g.tan()).abs() < 1e-14, "Psi_1 = tan gamma");
    }

    #[test]
    fn set_rotation_gives_omega() {
        let (x, y, m) = body(30);
        let (mut vx, mut vy) = (vec![0.0; 30], vec![0.0; 30]);
        set_rotation(&x, &y, &mut vx, &mut vy, &m, &(0usize..30), -0.4);
        let w = crate::measure::angular_velocity(&x, &y, &vx, &vy, &m, &(0usize..30));
        assert!((w + 0.4).abs() < 1e-14);
    }

    #[test]
    fn seeds_are_fixed_and_distinct() {
        // Pinned values: a change here changes every ensemble.
        assert_eq!(sample_seed(0, 0), 0xE220_A839_7B1D_CDAF);
        let mut seen = std::collections::HashSet::new();
        for s in 0..1000 {
            assert!(seen.insert(sample_seed(12345, s)));
        }
        let a: u64 = rand::RngExt::random(&mut rng_for(sample_seed(1, 2)));
        let b: u64 = rand::RngExt::random(&mut rng_for(sample_seed(1, 2)));
        assert_eq!(a, b);
    }

    proptest! {
        // A fixed seed: the same cases on every run and thread count.
        #![proptest_config(ProptestConfig { rng_seed: proptest::test_runner::RngSeed::Fixed(20041), ..ProptestConfig::with_cases(256) })]
        /// Whatever the seed, size and temperature, the centre-of-mass velocity and
        /// angular momentum vanish after removal (relative to the thermal speed).
        #[test]
        fn removal_is_exact(seed in any::<u64>(), n in 3usize..200, t in 1e-10f64..1.0) {
            let (x, y, m) = body(n);
            let (mut vx, mut vy) = (vec![0.0; n], vec![0.0; n]);
            let removal = MomentumRemoval::LinearAndAngular { x: &x, y: &y };
            maxwellian(&mut rng_for(seed), &m, &(0..n), t, removal, &mut vx, &mut vy).unwrap();
            let vth = t.sqrt();
            let v = com_velocity(&vx, &vy, &m, &(0..n));
            prop_assert!(v[0].abs() < 1e-14 * vth && v[1].abs() < 1e-14 * vth);
            let l = angular_momentum(&x, &y, &vx, &vy, &m, &(0..n));
            prop_assert!(l.abs() < 1e-13 * vth * n as f64);
        }

        /// Sample seeds of one base never collide for distinct samples.
        #[test]
        fn sample_seeds_differ(base in any::<u64>(), a in any::<u64>(), b in any::<u64>()) {
            prop_assume!(a != b);
            prop_assert_ne!(sample_seed(base, a), sample_seed(base, b));
        }
    }
}
