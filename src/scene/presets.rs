//! Ready-made scenes of the dissertation, as [`SceneSpec`]s a user can print, edit and
//! rerun (`restitution scene model-a > a.json`).

use super::spec::*;
use super::{Checks, StiffnessUnit};
use crate::forces::walls::WALL_CUTOFF;
use crate::forces::{FoldRule, SpringLaw};
use crate::integrate::Method;
use crate::lattice::Sampling;

/// Model A of Ch. 2.1.1: the triangular disk (R = `radius_over_d0` d0, 1459 points for 20)
/// falling at `v` (c) on the potential wall V0 e^{−a0 y} (Eq 2.1) with V0 = m c² a0 d0/2.
/// κ = m c²/d0² so that c = √(E/ρ) (crate docs). The disk starts just outside the wall's
/// range (a0 y > 40 for every point) so that the run begins at the edge of the interaction.
/// The dissertation's Fig 2.2 uses a0 = 500/R (25/d0), RK4 and Δt = 1.6·10⁻³ √(m/κ).
pub fn model_a(v: f64, theta: f64, a0: f64, radius_over_d0: f64, integrator: Method, dt: f64) -> SceneSpec {
    let d0 = 1.0 / radius_over_d0;
    let gap = WALL_CUTOFF / a0 + 0.25 * d0;
    SceneSpec {
        bodies: vec![BodySpec {
            name: "disk".into(),
            lattice: LatticeSpec::TriangularDisk { radius_over_d0, theta },
            springs: SpringsSpec {
                nearest: SpringLaw { ka: 1.0, kb: 0.0, eta: 0.0 },
                next_nearest: None,
                unit: StiffnessUnit::BondLength,
                unit_body: None,
            },
            point_mass: 1.0,
            position: [0.0, 1.0 + gap],
            velocity: [0.0, -v],
            omega: 0.0,
            temperature: 0.0,
            fixed: vec![],
        }],
        interactions: vec![InteractionSpec::PotentialWall {
            body: "disk".into(),
            a0,
            v0: a0 * d0 / 2.0,
            y_wall: 0.0,
            points: WallPoints::All,
        }],
        integrator,
        dt,
        stop: StopRule { t_max: gap / v.max(1e-12) + 60.0, at_separation: true, after: 0.0, until_quiet: false },
        seed: 0,
        checks: Checks::default(),
        dashpot: Default::default(),
    }
}

/// The dissertation's model-A time step 1.6·10⁻³ √(m/κ) in R/c for R = `radius_over_d0` d0.
pub fn model_a_dt(radius_over_d0: f64) -> f64 {
    1.6e-3 / radius_over_d0
}

/// The oblique scene of Ch. 4.1: a random disk (`n_disk` points, k_a = 1, k_b = 10⁻³) hits
/// a random wall (`n_wall` points, 8R × 2R, sides fixed, k_a = 10, k_b = 10⁻³; constants in
/// the disk's bond-length unit, see the crate docs) at incidence γ (rad from the normal)
/// with normal speed `v_n` (c); surface contact a0 = 300/R, V0 = a0 R/2 m c² (Eq 1.15),
/// roughness δ on both surfaces; the 4th-order symplectic scheme at Δt = 10⁻³ R/c.
/// Area-uniform sampling (Ch. 5 says "the same density"; the polar sampling of Ch. 1.3 is
/// [`Sampling::Polar`]).
pub fn oblique_ch4(gamma: f64, v_n: f64, n_disk: usize, n_wall: usize, roughness: f64, seed: u64) -> SceneSpec {
    // Start the disk's lowest point one threshold length plus a margin above the rough wall.
    let lift = 1.0 + 0.12 + 5.0 * roughness;
    let law = |ka: f64| SpringLaw { ka, kb: 1e-3, eta: 0.0 };
    let mut spec = random_disk_on_random_wall(
        (n_disk, law(1.0)),
        (n_wall, law(10.0)),
        roughness,
        vec![Side::Left, Side::Right],
        seed,
    );
    spec.bodies[0].position = [0.0, lift];
    spec.bodies[0].velocity = [v_n * gamma.tan(), -v_n];
    spec.stop.t_max = (lift - 1.0) / v_n + 40.0;
    spec
}

/// Duration of the Ch. 4.1 contact at v_n = 0.1c, R/c: t_end − t_start measured 8.9–13.0 R/c
/// over γ = 5.7°–80.5° and lattice seeds with the 1600 + 1600-point scene ([`oblique_ch4`],
/// force above 10⁻³ of its peak). Only used to centre the contact on the wall.
pub const OBLIQUE_CH4_CONTACT_TIME: f64 = 11.0;

/// How much earlier than the free fall of the disk's centre to y = 1 R the Ch. 4.1 contact
/// starts, R/c: the rough surfaces' outermost points come within l_th of each other ≈ 0.1 R
/// before (measured t_start = t_fall − 0.8 … 1.4 R/c at δ = 0.03 R).
pub const OBLIQUE_CH4_CONTACT_LEAD: f64 = 1.0;

/// [`oblique_ch4`] with the disk started at x₀ = −v_t (t_fall − t_lead + t_c/2), so that the
/// middle of the contact (t_fall = the free fall of the centre to y = 1 R, t_lead =
/// [`OBLIQUE_CH4_CONTACT_LEAD`], t_c = [`OBLIQUE_CH4_CONTACT_TIME`]) is at x = 0, the middle
/// of the 8R wall. At grazing incidence (v_t = 0.6c) the disk slides ≈ 6 R during contact:
/// started at x = 0 it would leave the wall at its fixed right end.
pub fn oblique_ch4_centred(gamma: f64, v_n: f64, n_disk: usize, n_wall: usize, roughness: f64, seed: u64) -> SceneSpec {
    let mut scene = oblique_ch4(gamma, v_n, n_disk, n_wall, roughness, seed);
    let disk = &mut scene.bodies[0];
    let v_t = disk.velocity[0];
    let t_fall = (disk.position[1] - 1.0) / v_n;
    disk.position[0] = -v_t * (t_fall - OBLIQUE_CH4_CONTACT_LEAD + 0.5 * OBLIQUE_CH4_CONTACT_TIME);
    scene
}

/// The oblique disk–wall scene of Ch. 5.1: a random disk of `n_disk` points (radius R, k_a^(d) = 1,
/// k_b = 10⁻³ k_a) hits a random `n_wall`-point 8R × 2R wall (k_a^(w) = `wall_ka_ratio` k_a^(d),
/// k_b^(w) = 10⁻³ k_a^(w); sides AND bottom fixed) at speed |v(0)| = `speed` (c) and incidence
/// `gamma` (rad from the normal): v_t = |v| sin γ, v_n = |v| cos γ. Surface roughness δ =
/// `roughness` (R) on both bodies; a0 = 300/R, V0 = a0 m c² R/2; Forest–Ruth, Δt = 10⁻³ R/c.
///
/// Springs are read in bond-length units with the disk's mean bond length as the unit for both
/// bodies (as [`oblique_ch4`]): Ch. 5's 800 + 4000 points (the same density) keep the ratio
/// k_a^(w)/k_a^(d) = 1/100, so the soft wall's sound speed is 0.1 c.
///
/// **Start.** The lattices are built once here (the same seed gives the same lattices when the
/// scene is run) and the disk is lifted so that its lowest point is `l_th` + 0.005 R above the
/// highest point of the wall's top surface: no point feels the wall at t = 0 and the free flight
/// lasts 0.005 R / v_n (at Ψ₁ = 10, v_n = 0.01 c, this is 0.5 R/c instead of the 27 R/c a fixed
/// margin like [`oblique_ch4`]'s would cost). The start x is chosen so that the contact is centred
/// on the wall: x0 = −v_t (t_free + t_c/2) with the contact-time estimate
/// [`ch5_contact_time_estimate`], but never beyond x0 = −3 R: a soft-wall contact of ≈ 100 R/c at
/// v_t ≈ 0.1 c slides ≈ 10 R, more than the 8R wall, and then starts near its left end.
pub fn oblique_ch5(
    gamma: f64,
    speed: f64,
    n_disk: usize,
    n_wall: usize,
    wall_ka_ratio: f64,
    roughness: f64,
    seed: u64,
) -> SceneSpec {
    oblique_ch5_read(gamma, speed, n_disk, n_wall, wall_ka_ratio, roughness, seed, None)
}

/// [`oblique_ch5`] under the surface reading `reading` (applied with sample seed `seed` before the
/// start height is measured, so the lift is that of the lattices the reading builds); `None` is
/// [`oblique_ch5`] itself.
#[allow(clippy::too_many_arguments)]
pub fn oblique_ch5_read(
    gamma: f64,
    speed: f64,
    n_disk: usize,
    n_wall: usize,
    wall_ka_ratio: f64,
    roughness: f64,
    seed: u64,
    reading: Option<&SurfaceReading>,
) -> SceneSpec {
    let (v_t, v_n) = (speed * gamma.sin(), speed * gamma.cos());
    let law = |ka: f64| SpringLaw { ka, kb: 1e-3 * ka, eta: 0.0 };
    let margin = 0.005;
    let provisional_lift = 1.0 + 0.5 + 10.0 * roughness;
    let mut spec = random_disk_on_random_wall(
        (n_disk, law(1.0)),
        (n_wall, law(wall_ka_ratio)),
        roughness,
        vec![Side::Left, Side::Right, Side::Bottom],
        seed,
    );
    if let Some(r) = reading {
        r.apply(&mut spec, seed);
    }
    spec.bodies[0].position = [0.0, provisional_lift];
    spec.bodies[0].velocity = [v_t, -v_n];
    // The gap between the disk's lowest point and the wall's highest top point, from the built
    // lattices: it depends only on the lattices (and on whether the scene builds), so it is
    // computed once per lattice key and reused for every angle and speed of a sweep.
    let key = LatticeKey {
        n_disk,
        n_wall,
        wall_ka_bits: wall_ka_ratio.to_bits(),
        roughness_bits: roughness.to_bits(),
        seed,
        lift_bits: provisional_lift.to_bits(),
        reading: reading.map_or(0, |r| crate::harness::bootstrap::seed_of(&format!("{r:?}"))),
    };
    let (lift, gap) = match lattice_extent(key, || {
        spec.build().ok().map(|sim| {
            let p = sim.state.split();
            let (disk, wall) = (sim.body("disk").expect("named"), sim.body("wall").expect("named"));
            let low = disk.range.clone().map(|i| p.y[i]).fold(f64::INFINITY, f64::min) - provisional_lift;
            let high = wall.top.iter().map(|&i| p.y[i as usize]).fold(f64::NEG_INFINITY, f64::max);
            (high - low, disk.spacing)
        })
    }) {
        Some((reach, spacing)) => (reach + spacing + margin, spacing + margin),
        // An invalid scene keeps the provisional lift; running it reports the error.
        None => (provisional_lift, provisional_lift - 1.0),
    };
    // Free flight until the lowest point reaches the highest wall point.
    let t_free = gap / v_n.max(1e-12);
    let t_c = ch5_contact_time_estimate(v_n, wall_ka_ratio);
    // Never start beyond x = −3 R (the wall spans ±4 R): a contact longer than the wall allows
    // (v_t t_c > 6 R, soft wall at grazing incidence) then starts near the wall's left end.
    spec.bodies[0].position = [(-v_t * (t_free + 0.5 * t_c)).max(-3.0), lift];
    spec.stop.t_max = t_free + 4.0 * t_c + 20.0;
    spec
}

/// What [`oblique_ch5`]'s starting height depends on: the two lattices (point counts, roughness,
/// seed), the wall's spring ratio (which decides only whether the scene is valid) and the
/// provisional lift the lattices are measured at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct LatticeKey {
    n_disk: usize,
    n_wall: usize,
    wall_ka_bits: u64,
    roughness_bits: u64,
    seed: u64,
    lift_bits: u64,
    /// FNV-1a of the surface reading's `Debug` text, 0 for none.
    reading: u64,
}

/// `measure()` for `key`, computed once per process: (highest wall point − lowest disk point
/// relative to the disk's centre, disk spacing), or `None` when the scene does not build. A
/// full-fidelity Ch. 5 plan lists ≈ 6 000 impacts on a few hundred lattices; building each
/// run's lattices (spade triangulation, bond tables, ≈ 5 ms) only for this number made listing
/// the plan take minutes.
fn lattice_extent(key: LatticeKey, measure: impl FnOnce() -> Option<(f64, f64)>) -> Option<(f64, f64)> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static MEMO: OnceLock<Mutex<HashMap<LatticeKey, Option<(f64, f64)>>>> = OnceLock::new();
    let memo = MEMO.get_or_init(Default::default);
    if let Some(v) = memo.lock().expect("memo lock").get(&key) {
        return *v;
    }
    // Measured outside the lock, so that plans built on several threads do not wait on each other.
    let v = measure();
    memo.lock().expect("memo lock").insert(key, v);
    v
}

/// `spec` with every body's nearest-neighbour spring constants k_a, k_b multiplied by `factor`
/// and the step divided by √factor (so ω Δt is unchanged): the stiffness readings of Ch. 4–5
/// (REPORT.md, `random_lattice_ka_units`; factor 24.3 takes the measured E ≈ 390 m c²/R² to the
/// dissertation's 9.54·10³).
pub fn stiffened(mut spec: SceneSpec, factor: f64) -> SceneSpec {
    for b in &mut spec.bodies {
        b.springs.nearest.ka *= factor;
        b.springs.nearest.kb *= factor;
    }
    spec.dt /= factor.sqrt();
    spec
}

/// `spec` with every disk–elastic-wall contact under the rule `folds` for folded wall surfaces.
pub fn with_folds(mut spec: SceneSpec, folds: FoldRule) -> SceneSpec {
    for it in &mut spec.interactions {
        if let InteractionSpec::SurfaceContact { folds: rule, .. } = it {
            *rule = folds;
        }
    }
    spec
}

/// A rough estimate of the contact time (R/c) of Ch. 5's disk on its wall at normal speed `v_n`
/// (c), used only to centre the contact on the wall and to bound the run ([`oblique_ch5`]).
///
/// Measured with `examples/ch5_scene.rs` and `restitution scene` (800 + 4000 points, seed 1):
/// hard wall (k_a^(w) = 10 k_a^(d)), |v| = 0.1 c: t_contact = 12.5, 10.0, 13.5 R/c at γ = 0°, 60°,
/// 80°; soft wall (k_a^(w) = k_a^(d)/100), γ = 0°, v_n = 0.1 c: 81 R/c at δ = 0 and 124 R/c at
/// δ = 0.01 R (the wall's sound speed is 0.1 c: the contact is long and repeated). The estimate
/// is 12 R/c for walls at least as hard as the disk and 100 R/c for softer ones, whatever v_n.
pub fn ch5_contact_time_estimate(v_n: f64, wall_ka_ratio: f64) -> f64 {
    let _ = v_n;
    if wall_ka_ratio >= 1.0 {
        12.0
    } else {
        100.0
    }
}

/// The disk–wall pair of Ch. 4.1 and 5.1: a random disk (`disk` = points, spring law; radius R,
/// area-uniform sampling) above a random 8R × 2R wall (`wall` = points, spring law; top at
/// y = 0, `fixed` sides), both with roughness δ and springs in the disk's bond-length unit;
/// surface contact a0 = 300/R, V0 = a0 m c² R/2 (Eq 1.15); Forest–Ruth at Δt = 10⁻³ R/c. The
/// disk is at rest at the origin and `stop.t_max` is a placeholder: the callers set the start
/// and the time limit.
fn random_disk_on_random_wall(
    disk: (usize, SpringLaw),
    wall: (usize, SpringLaw),
    roughness: f64,
    fixed: Vec<Side>,
    seed: u64,
) -> SceneSpec {
    let a0 = 300.0;
    SceneSpec {
        bodies: vec![
            BodySpec {
                name: "disk".into(),
                lattice: LatticeSpec::RandomDisk {
                    n: disk.0,
                    radius: 1.0,
                    sampling: Sampling::Uniform,
                    roughness,
                    roughness_mode: Default::default(),
                    roughness_draw: Default::default(),
                    roughness_seed: None,
                    options: Default::default(),
                },
                springs: SpringsSpec {
                    nearest: disk.1,
                    next_nearest: None,
                    unit: StiffnessUnit::BondLength,
                    unit_body: None,
                },
                point_mass: 1.0,
                position: [0.0, 0.0],
                velocity: [0.0, 0.0],
                omega: 0.0,
                temperature: 0.0,
                fixed: vec![],
            },
            BodySpec {
                name: "wall".into(),
                lattice: LatticeSpec::RandomRect {
                    n: wall.0,
                    width: 8.0,
                    height: 2.0,
                    roughness,
                    roughness_draw: Default::default(),
                    surface: Default::default(),
                },
                springs: SpringsSpec {
                    nearest: wall.1,
                    next_nearest: None,
                    unit: StiffnessUnit::BondLength,
                    unit_body: Some("disk".into()),
                },
                point_mass: 1.0,
                position: [0.0, 0.0],
                velocity: [0.0, 0.0],
                omega: 0.0,
                temperature: 0.0,
                fixed,
            },
        ],
        interactions: vec![InteractionSpec::SurfaceContact {
            disk: "disk".into(),
            wall: "wall".into(),
            a0,
            v0: a0 / 2.0,
            l_th: None,
            folds: Default::default(),
            ends: Default::default(),
        }],
        integrator: Method::ForestRuth,
        dt: 1e-3,
        stop: StopRule { t_max: 1.0, at_separation: true, after: 0.0, until_quiet: false },
        seed,
        checks: Checks::default(),
        dashpot: Default::default(),
    }
}

/// The Ch. 6 scene: the 1099-point random disk (Ch. 6.1: "N = 1099"; k_a = 1, k_b = 10⁻³ in
/// bond-length units, Ch. 4.1's disk; dashpots η = `eta` m/(R/c) on every spring, Eq 6.2/6.4,
/// acting on the full relative velocity, [`crate::forces::DashpotMode::Full`], as printed) on
/// the potential wall V0 e^{−a0 y} with a0 = 300/R and V0 = a0 m c² R/2 (Ch. 6 gives neither:
/// these are Ch. 1.3's disk–wall constants, Eq 1.15), pressed by the total load `load` (m c²/R,
/// spread as −P/N ŷ per point, Eq 6.2; 0 = none) and falling at `v` (c). The disk starts with
/// its lowest point `gap` (R) above the wall. Forest–Ruth at Δt = `dt`; energy checks off
/// (dashpots and the load do work). Lattice seed `seed`.
pub fn random_disk_on_potential_wall(n: usize, eta: f64, load: f64, v: f64, gap: f64, dt: f64, seed: u64) -> SceneSpec {
    let a0 = 300.0;
    let mut interactions = vec![InteractionSpec::PotentialWall {
        body: "disk".into(),
        a0,
        v0: a0 / 2.0,
        y_wall: 0.0,
        points: WallPoints::All,
    }];
    if load != 0.0 {
        interactions.push(InteractionSpec::Load { body: "disk".into(), total: [0.0, -load] });
    }
    SceneSpec {
        bodies: vec![BodySpec {
            name: "disk".into(),
            lattice: LatticeSpec::RandomDisk {
                n,
                radius: 1.0,
                sampling: Sampling::Uniform,
                roughness: 0.0,
                roughness_mode: Default::default(),
                roughness_draw: Default::default(),
                roughness_seed: None,
                options: Default::default(),
            },
            springs: SpringsSpec {
                nearest: SpringLaw { ka: 1.0, kb: 1e-3, eta },
                next_nearest: None,
                unit: StiffnessUnit::BondLength,
                unit_body: None,
            },
            point_mass: 1.0,
            position: [0.0, 1.0 + gap],
            velocity: [0.0, -v],
            omega: 0.0,
            temperature: 0.0,
            fixed: vec![],
        }],
        interactions,
        integrator: Method::ForestRuth,
        dt,
        stop: StopRule { t_max: gap / v.max(1e-12) + 200.0, at_separation: true, after: 0.0, until_quiet: false },
        seed,
        checks: Checks { energy_every: 0, ..Checks::default() },
        dashpot: crate::forces::DashpotMode::Full,
    }
}

/// Disk radius of Ch. 3's triangular disk in lattice constants (1459 points, as model A).
pub const CH3_RADIUS_OVER_D0: f64 = 20.0;

/// The normal impact of Ch. 3.2: model A's triangular disk (R = 20 d0, 1459 points, κ = m c²/d0²,
/// orientation `theta`) falls at `v` (c) on a square-lattice elastic wall of thickness
/// T_w = 2R / `dd_over_tw` and width `width_over_dd` disk diameters (the dissertation: 4), whose
/// two sides (left and right columns) are fixed and whose bottom is free (a clamped plate, as in
/// Sondergaard et al.'s experiment).
///
/// **Wall springs** (App. C): NN k₁ and NNN k₂ from
/// [`crate::theory::square_lattice::wall_springs_matching_triangular_disk`], so that the wall's
/// Young's modulus normal to its surface (Eq C.14 along y) equals the disk's E = 2κ/√3, at the
/// wall Poisson ratio `nu_wall` (Eq C.17; Ch. 3 leaves it free). ν = 1/3 gives k₁ = 2k₂, the
/// isotropic square lattice. The constants are absolute (m c²/R²): in 2D the moduli of C.1–C.2
/// do not depend on the lattice spacing.
///
/// **Wall lattice**: spacing ≈ `wall_spacing` (R), adjusted so that the thickness is exact,
/// T_w = (n_y − 1) a; n_x = round(W/a) + 1 columns. The dissertation's 6400-point wall (160 × 40
/// at T_w = 2R) has a ≈ d0 = 0.05 R. Point mass ρ a² with ρ the disk's density m/(√3 d0²/2), so
/// that the wall's density (and its sound speeds) do not depend on the spacing; with one mass m
/// per point and a = d0 the wall would be 13 % lighter (ρ_w/ρ_d = √3/2).
///
/// **Contact**: the surface contact of Eq 1.15–1.16 between the disk's boundary points and the
/// wall's top springs, a0 = 100/d0 = 2000/R (Ch. 3.2), V0 = m c² a0 d0/2 = 50 m c² (model A's
/// V0 of Eq 2.1; Eq 1.15's a0 R/2 would be 1000 m c²: V0 only shifts the contact distance, by
/// ln(20)/a0 = 1.5·10⁻³ R), l_th = d0 (the disk's bond length, Eq 1.16). The disk starts with its
/// centre 1 + 1.25 d0 above the wall's top row. Forest–Ruth at Δt = 10⁻² R/c (Ch. 3.2).
pub fn elastic_wall_ch3(
    v: f64,
    dd_over_tw: f64,
    theta: f64,
    width_over_dd: f64,
    wall_spacing: f64,
    nu_wall: f64,
) -> SceneSpec {
    let d0 = 1.0 / CH3_RADIUS_OVER_D0;
    let kappa = CH3_RADIUS_OVER_D0 * CH3_RADIUS_OVER_D0;
    // An invalid ν gives NaN springs, which the scene's validation reports by name.
    let (k1, k2) = crate::theory::square_lattice::wall_springs_matching_triangular_disk(kappa, nu_wall)
        .unwrap_or((f64::NAN, f64::NAN));
    let thickness = 2.0 / dd_over_tw;
    let width = 2.0 * width_over_dd;
    let ny = ((thickness / wall_spacing).round() as usize).max(1) + 1;
    let a = thickness / (ny - 1) as f64;
    let nx = (width / a).round() as usize + 1;
    let rho = 2.0 / (3f64.sqrt() * d0 * d0);
    let a0 = 100.0 / d0;
    let lift = 1.0 + 1.25 * d0;
    let law = |ka: f64| SpringLaw { ka, kb: 0.0, eta: 0.0 };
    SceneSpec {
        bodies: vec![
            BodySpec {
                name: "disk".into(),
                lattice: LatticeSpec::TriangularDisk { radius_over_d0: CH3_RADIUS_OVER_D0, theta },
                springs: SpringsSpec {
                    nearest: law(1.0),
                    next_nearest: None,
                    unit: StiffnessUnit::BondLength,
                    unit_body: None,
                },
                point_mass: 1.0,
                position: [0.0, lift],
                velocity: [0.0, -v],
                omega: 0.0,
                temperature: 0.0,
                fixed: vec![],
            },
            BodySpec {
                name: "wall".into(),
                lattice: LatticeSpec::SquareRect { nx, ny, spacing: a },
                springs: SpringsSpec {
                    nearest: law(k1),
                    next_nearest: Some(law(k2)),
                    unit: StiffnessUnit::Absolute,
                    unit_body: None,
                },
                point_mass: rho * a * a,
                position: [0.0, 0.0],
                velocity: [0.0, 0.0],
                omega: 0.0,
                temperature: 0.0,
                fixed: vec![Side::Left, Side::Right],
            },
        ],
        interactions: vec![InteractionSpec::SurfaceContact {
            disk: "disk".into(),
            wall: "wall".into(),
            a0,
            v0: a0 * d0 / 2.0,
            l_th: None,
            folds: Default::default(),
            ends: Default::default(),
        }],
        integrator: Method::ForestRuth,
        dt: 1e-2,
        stop: StopRule {
            t_max: (lift - 1.0) / v.max(1e-12) + 80.0,
            at_separation: true,
            after: 0.0,
            until_quiet: false,
        },
        seed: 0,
        checks: Checks::default(),
        dashpot: Default::default(),
    }
}

/// The readings of Ch. 4–5's unstated choices, applied to an oblique disk–wall scene
/// ([`oblique_ch4`], [`oblique_ch5`]); `reproductions/shared/ch4.rs` ("Readings of the
/// text") quotes the text for each field. [`SurfaceReading::PRESENT`] is what every case
/// ran before the readings were written down; [`SurfaceReading::literal_ch4`] is Ch. 4's
/// words read literally.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceReading {
    /// The wall's surface and sides (choice 1).
    pub wall_surface: crate::lattice::RectSurface,
    /// The disk's boundary ring and sliver filter (choice 2).
    pub disk_options: crate::lattice::DiskOptions,
    /// A folding roughness draw, on both bodies (choice 3).
    pub roughness_draw: crate::lattice::RoughnessDraw,
    /// The disk's point sampling (choice 4).
    pub sampling: Sampling,
    /// The ensemble (choice 6): `Some(k)` keeps both lattices (and the wall's roughness) of
    /// lattice `k` — the scene seed becomes `k` — and redraws only the disk's roughness,
    /// from the sample's own seed; `None` redraws everything per sample.
    pub fixed_lattice: Option<u64>,
    /// The wall's spring constants in its own bond length instead of the disk's (choice 7).
    pub wall_own_unit: bool,
    /// The contact force beyond a spring's ends (choice 8).
    pub ends: crate::forces::SpringEnds,
}

impl SurfaceReading {
    /// The readings every case ran before 2026-12-21: populated wall chain, boundary ring and
    /// sliver filter, redrawn folding draws, uniform sampling, everything redrawn per sample,
    /// the disk's bond length for both bodies, central force beyond a spring's end.
    pub const PRESENT: SurfaceReading = SurfaceReading {
        wall_surface: crate::lattice::RectSurface::Chain,
        disk_options: crate::lattice::DiskOptions { ring: true, sliver_factor: Some(3.0) },
        roughness_draw: crate::lattice::RoughnessDraw::Redraw,
        sampling: Sampling::Uniform,
        fixed_lattice: None,
        wall_own_unit: false,
        ends: crate::forces::SpringEnds::Vertex,
    };

    /// Ch. 4's words read literally: hull-surfaced wall of random points, no ring or sliver
    /// filter, plain Gaussian roughness, polar sampling, fixed lattice `lattice` with the
    /// disk's roughness redrawn per sample, the disk's bond length for both bodies (the unit
    /// reading the words support together), force along the spring's normal everywhere.
    pub const fn literal_ch4(lattice: u64) -> SurfaceReading {
        SurfaceReading {
            wall_surface: crate::lattice::RectSurface::Hull,
            disk_options: crate::lattice::DiskOptions::LITERAL,
            roughness_draw: crate::lattice::RoughnessDraw::Plain,
            sampling: Sampling::Polar,
            fixed_lattice: Some(lattice),
            wall_own_unit: false,
            ends: crate::forces::SpringEnds::Normal,
        }
    }

    /// Ch. 5's words read literally (`reproductions/shared/ch5.rs`, "Readings of the text"): as
    /// [`SurfaceReading::literal_ch4`] but uniform sampling ("with the same density") and every
    /// lattice redrawn per sample ("100 samples in random numbers").
    pub const fn literal_ch5() -> SurfaceReading {
        SurfaceReading { sampling: Sampling::Uniform, fixed_lattice: None, ..SurfaceReading::literal_ch4(0) }
    }

    /// Applies the reading to an oblique scene whose body 0 is the random disk and body 1 the
    /// random wall; `sample_seed` is the sample's own seed (the scene's seed under
    /// `fixed_lattice: None`, the disk roughness's seed otherwise). Heights are unchanged:
    /// [`oblique_ch4`]'s start lift does not depend on the lattices (a scene that then starts
    /// in contact is rejected when it is built).
    pub fn apply(&self, spec: &mut SceneSpec, sample_seed: u64) {
        if let LatticeSpec::RandomDisk { sampling, roughness_draw, roughness_seed, options, .. } =
            &mut spec.bodies[0].lattice
        {
            *sampling = self.sampling;
            *roughness_draw = self.roughness_draw;
            *options = self.disk_options;
            *roughness_seed = self.fixed_lattice.map(|_| sample_seed);
        }
        if let LatticeSpec::RandomRect { roughness_draw, surface, .. } = &mut spec.bodies[1].lattice {
            *roughness_draw = self.roughness_draw;
            *surface = self.wall_surface;
        }
        if self.wall_own_unit {
            spec.bodies[1].springs.unit_body = None;
        }
        for it in &mut spec.interactions {
            if let InteractionSpec::SurfaceContact { ends, .. } = it {
                *ends = self.ends;
            }
        }
        spec.seed = self.fixed_lattice.unwrap_or(sample_seed);
    }
}
