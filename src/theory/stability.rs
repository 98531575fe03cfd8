//! Linear stability of the integrators on the harmonic oscillator ẍ = −ω² x: the largest
//! ω Δt for which one step's transfer matrix has no eigenvalue outside the unit circle.
//!
//! This is the textbook yardstick for how far a step can go (Hairer, Lubich and Wanner,
//! *Geometric Numerical Integration*, Ch. I.5 and VI.3): velocity Verlet is stable for
//! ω Δt < 2, classical RK4 for ω Δt < 2√2 ≈ 2.83, Forest–Ruth for ω Δt < 1.573. A scene's
//! stiffest mode ω_max then bounds Δt by `limit / ω_max`. The bounds are computed here
//! from the crate's own steppers ([`crate::integrate::Stepper`]) rather than quoted, so that
//! they are the bounds of the code that runs: one step from (x, v) = (1, 0) and from (0, 1)
//! gives the transfer matrix M; a symplectic M has det 1 and is stable iff |tr M| ≤ 2; in
//! general the test is the spectral radius ρ(M) ≤ 1 (RK4's M is contracting below its bound).
//!
//! The dissertation gives no stability analysis; its steps (RK4 1.6·10⁻³ √(m/κ) in Ch. 2.1.3,
//! Forest–Ruth 5·10⁻³ √(m/κ), 10⁻³ R/c in Ch. 4–5) are far inside these bounds. The
//! `stability_dt` case compares the measured largest stable step of impacts with them.

use crate::error::Fault;
use crate::integrate::{Dynamics, Method, State, Stepper};

/// ẍ = −x (ω = 1), one coordinate.
struct Oscillator;

impl Dynamics for Oscillator {
    fn accelerations(&mut self, _t: f64, state: &State, a: &mut [f64]) -> Result<(), Fault> {
        a[0] = -state.q[0];
        Ok(())
    }
}

/// The one-step transfer matrix of `method` on ẍ = −x at step `h`: columns are the step's
/// images of (x, v) = (1, 0) and (0, 1).
pub fn transfer_matrix(method: Method, h: f64) -> [[f64; 2]; 2] {
    let image = |x: f64, v: f64| {
        let mut s = State::with_dim(1);
        s.q[0] = x;
        s.v[0] = v;
        let mut stepper = Stepper::with_dim(method, 1);
        stepper.step(&mut Oscillator, &mut s, h).expect("the oscillator cannot fault");
        [s.q[0], s.v[0]]
    };
    let (a, b) = (image(1.0, 0.0), image(0.0, 1.0));
    [[a[0], b[0]], [a[1], b[1]]]
}

/// Spectral radius of a real 2 × 2 matrix.
pub fn spectral_radius(m: [[f64; 2]; 2]) -> f64 {
    let tr = m[0][0] + m[1][1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let disc = tr * tr / 4.0 - det;
    if disc >= 0.0 {
        let s = disc.sqrt();
        (tr / 2.0 + s).abs().max((tr / 2.0 - s).abs())
    } else {
        det.abs().sqrt()
    }
}

/// The largest ω Δt at which `method` is stable on the harmonic oscillator (ρ(M) ≤ 1 + 10⁻¹²
/// for every smaller step on a fine scan, refined by bisection to 10⁻¹⁰): 2 for velocity
/// Verlet, 2√2 for RK4, ≈ 1.5734 for Forest–Ruth; PEFRL's is computed the same way.
pub fn linear_stability_limit(method: Method) -> f64 {
    let stable = |h: f64| spectral_radius(transfer_matrix(method, h)) <= 1.0 + 1e-12;
    // Scan upwards from a small step to the first unstable one (the first instability is
    // what bounds a run; some schemes regain stability on islands beyond it).
    let mut lo = 1e-3;
    let mut hi = lo;
    while stable(hi) {
        lo = hi;
        hi += 1e-3;
        assert!(hi < 10.0, "{method} stable beyond ω Δt = 10 on the oscillator");
    }
    while hi - lo > 1e-10 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_bounds_are_recovered() {
        assert!((linear_stability_limit(Method::VelocityVerlet) - 2.0).abs() < 1e-8);
        assert!((linear_stability_limit(Method::Rk4) - 8f64.sqrt()).abs() < 1e-8);
        // Forest–Ruth: 1.5734, the commonly quoted bound of the Yoshida/Forest–Ruth composition.
        assert!((linear_stability_limit(Method::ForestRuth) - 1.5734).abs() < 1e-3);
        let pefrl = linear_stability_limit(Method::Pefrl);
        assert!(pefrl > 2.0 && pefrl < 10.0, "{pefrl}");
    }

    #[test]
    fn symplectic_steps_have_unit_determinant() {
        for m in [Method::VelocityVerlet, Method::ForestRuth, Method::Pefrl] {
            let t = transfer_matrix(m, 0.7);
            let det = t[0][0] * t[1][1] - t[0][1] * t[1][0];
            assert!((det - 1.0).abs() < 1e-13, "{m}: det {det}");
        }
    }
}
