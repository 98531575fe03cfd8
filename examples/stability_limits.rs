//! Largest stable time step of each integrator for model A on the potential wall, against
//! the wall stiffness a0 (groundwork for the `stability_dt` case's chart).
//!
//! Scene: `scene::presets::model_a` with R = 10 d0 (367 points), v = 0.1c, θ = π/72, the
//! scene's default checks (a run whose relative energy error exceeds 10⁻² or whose state
//! turns non-finite stops with `SimError::BlowUp`). For each method and a0 R, the step is
//! bisected in log Δt between 10⁻³ and 4 √(m/κ): a step counts as stable when the impact
//! completes without a blow-up. Stability need not be monotone in Δt; the bisection reports
//! the boundary it brackets, to 2 % in Δt.
//!
//! ```sh
//! cargo run --release --example stability_limits
//! ```
//! Prints one line per (method, a0 R): the limit in √(m/κ), the relative energy error of
//! the last stable run and the last failure's message.

use restitution::error::SimError;
use restitution::harness::Job;
use restitution::integrate::Method;
use restitution::scene::presets;

/// Disk radius in lattice constants: Δt in √(m/κ) = Δt in R/c × R/d0.
const R_OVER_D0: f64 = 10.0;

/// Runs one impact; `Ok(energy error)` or the failure.
fn attempt(method: Method, a0: f64, dt_lattice: f64) -> Result<f64, String> {
    let scene = presets::model_a(0.1, std::f64::consts::PI / 72.0, a0, R_OVER_D0, method, dt_lattice / R_OVER_D0);
    match Job::impact(scene).run() {
        Ok((o, _)) => Ok(o.get("energy_error").copied().unwrap_or(f64::NAN)),
        Err(SimError::BlowUp(b)) => Err(format!("blow-up: {b}")),
        Err(e) => Err(e.to_string()),
    }
}

fn main() {
    println!("{:<16} {:>7} {:>14} {:>12}  last failure", "method", "a0 R", "dt_max √(m/κ)", "|ΔE/E| there");
    for method in Method::ALL {
        for a0 in [100.0, 300.0, 1000.0, 3000.0] {
            let (mut lo, mut hi) = (1e-3f64, 4.0f64);
            let mut err_lo = match attempt(method, a0, lo) {
                Ok(e) => e,
                Err(why) => {
                    println!("{:<16} {a0:>7} unstable even at {lo}: {why}", method.to_string());
                    continue;
                }
            };
            let mut why_hi = match attempt(method, a0, hi) {
                Ok(_) => {
                    println!("{:<16} {a0:>7} stable up to {hi} (not bracketed)", method.to_string());
                    continue;
                }
                Err(w) => w,
            };
            while hi / lo > 1.02 {
                let mid = (lo * hi).sqrt();
                match attempt(method, a0, mid) {
                    Ok(e) => (lo, err_lo) = (mid, e),
                    Err(w) => (hi, why_hi) = (mid, w),
                }
            }
            println!("{:<16} {a0:>7} {lo:>14.4} {err_lo:>12.2e}  {why_hi}", method.to_string());
        }
    }
}
