//! The disk-on-wall runs of Ch. 6.1 (Figs 6.1, 6.2): the 1099-point random disk with
//! dashpots η = 100 m/(R/c) pressed on the potential wall by a load P spread as P/N per point
//! (Eq. 6.2), as a [`DiskOnWall`] job (Newton's static equilibrium, optionally the damped
//! relaxation).
//!
//! **Scene.** `scene::presets::random_disk_on_potential_wall`: k_a = 1, k_b = 10⁻³ in
//! bond-length units (Ch. 4.1's disk: Ch. 6 gives no spring constants), wall a0 = 300/R,
//! V0 = a0 m c² R/2 (Ch. 1.3's disk–wall constants, Eq. 1.15: Ch. 6 gives none), velocity
//! Verlet at Δt = 5·10⁻⁴ R/c for the damped runs (the dashpots set the stability limit:
//! Verlet blows up between 1.5·10⁻³ and 2·10⁻³ R/c, see `fig6_03`). **Gravity or load.** Eq. 6.2's −P/N ŷ on every point *is* a
//! uniform gravity g = P/(N m) ("we put the disk in a gravitational field"): the load is
//! applied as such (`InteractionSpec::Load`), there is no second field.

use crate::harness::jobs::{DampedRest, DiskOnWall, Pin};
use crate::harness::{Job, RunConfig, RunSpec};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;

/// Points in the disk (Ch. 6.1: "N = 1099").
pub const POINTS: usize = 1099;
/// Dashpot η_dis, m/(R/c) (Ch. 6.1).
pub const ETA: f64 = 100.0;
/// Time step of the damped runs, R/c.
pub const DT: f64 = 5e-4;
/// Newton's tolerance: residual force ≤ 10⁻⁶ P/N on every coordinate.
pub const NEWTON_RTOL: f64 = 1e-6;
/// "At rest": residual force ≤ 10⁻³ P/N on every coordinate.
pub const REST_RTOL: f64 = 1e-3;
/// Loads of Fig 6.2, m c²/R (Ch. 6.1: "from 4.0 × 10⁻³ mc²/R to 1.0 × 10⁻² mc²/R").
pub const LOADS: [f64; 7] = [4e-3, 5e-3, 6e-3, 7e-3, 8e-3, 9e-3, 1e-2];
/// Poisson's ratio of our random lattice (fig4_03).
pub const NU_OURS: f64 = super::RANDOM_LATTICE_NU;
/// The dissertation's E, m c²/R² (Ch. 4.1, Ch. 5.1).
pub const E_DIS: f64 = super::DISSERTATION_E;
/// The dissertation's ν (Ch. 4.1; Ch. 6.1: "ν = 0.075 in our case").
pub const NU_DIS: f64 = 0.075;

/// Lattices (samples) of Figs 6.2 and 6.3: quick 1, full 5 (the text: "if we take more sample by
/// changing configuration … data may be fitted precisely").
pub fn lattices(cfg: &RunConfig) -> u64 {
    super::samples(cfg, 1, 5)
}

/// Lattice seed of sample `s` ([`super::lattice_seed`]).
pub use super::lattice_seed as seed;

/// A disk-on-wall run labelled `label` at load `load` (m c²/R), lattice seed `seed`.
pub fn run(label: String, load: f64, seed: u64, pin: Pin, damped: Option<DampedRest>) -> RunSpec {
    let mut scene = presets::random_disk_on_potential_wall(POINTS, ETA, load, 0.0, 0.1, DT, seed);
    scene.integrator = Method::VelocityVerlet;
    let coords = BTreeMap::from([("load".into(), load), ("seed".into(), seed as f64)]);
    let job = Job::DiskOnWall(DiskOnWall {
        scene: Box::new(scene),
        body: "disk".into(),
        pin,
        newton_rtol: NEWTON_RTOL,
        damped,
        positions: false,
    });
    RunSpec { label, coords, job }
}

/// Young's modulus of our lattice, m c²/R², from the mean bond length `ell` (R):
/// E = (E/k) k, k = k_a m c²/ℓ² (bond-length units, `src/lib.rs`).
pub fn young_ours(ell: f64) -> f64 {
    super::RANDOM_LATTICE_E_OVER_K / (ell * ell)
}
