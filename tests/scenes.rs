//! Whole scenes: impacts conserve what they should, blow-ups are typed errors, bad
//! parameters are named, ensembles do not depend on the thread count.

use restitution::error::{Fault, SimError};
use restitution::integrate::Method;
use restitution::scene::{ensemble, presets, run_impact, LatticeSpec, RunOptions, SceneSpec};

fn every(n: u64) -> RunOptions {
    RunOptions { record_every: n, ..Default::default() }
}

/// A small model-A disk (R = 8 d0) so that the quick tier stays quick.
fn small_model_a(v: f64, method: Method, dt: f64) -> SceneSpec {
    presets::model_a(v, 0.1, 200.0, 8.0, method, dt)
}

#[test]
fn model_a_bounces_with_e_below_one_and_conserves_energy() {
    let spec = small_model_a(0.1, Method::VelocityVerlet, presets::model_a_dt(8.0) * 4.0);
    let mut sim = spec.build().unwrap();
    let rec = run_impact(&mut sim, "disk", &spec.stop, every(50)).unwrap();
    let e = rec.e.unwrap();
    assert!(e > 0.5 && e < 1.0, "e = {e}");
    assert!(rec.max_energy_error < 1e-4, "energy error {}", rec.max_energy_error);
    // Energy bookkeeping: what the COM lost went into the disk's internal motion.
    let m = sim.state.len() as f64;
    let lost = 0.5 * m * 0.1f64.powi(2) * (1.0 - e * e);
    assert!(
        (rec.internal_energy_after - lost).abs() < 1e-3 * 0.5 * m * 0.01,
        "internal {} vs lost {}",
        rec.internal_energy_after,
        lost
    );
    // Normal impact of a symmetric-ish disk: almost no tangential impulse.
    assert!(rec.impulse[0].abs() < 1e-3 * rec.impulse[1].abs());
    let t = rec.timing.unwrap();
    assert!(t.duration() > 1.0 && t.duration() < 20.0, "contact time {}", t.duration());
}

#[test]
fn a_time_step_beyond_the_stability_limit_stops_with_a_typed_error() {
    // Velocity Verlet is stable for ω Δt < 2. The stiffest bulk mode of the triangular
    // lattice has ω_max = √6 √(κ/m) (largest eigenvalue of Σ_δ (1 − cos k·δ) δ̂δ̂ᵀ over
    // the six neighbours is 6), so Δt = 1.0 √(m/κ) gives ω Δt ≈ 2.45, beyond the limit.
    // (κ = 64 m c²/R² for R = 8 d0, so √(m/κ) = 1/8 R/c.)
    let spec = small_model_a(0.1, Method::VelocityVerlet, 1.0 / 8.0);
    let mut sim = spec.build().unwrap();
    match run_impact(&mut sim, "disk", &spec.stop, every(50)) {
        Err(SimError::BlowUp(b)) => {
            assert!(matches!(b.fault, Fault::NonFinite { .. } | Fault::EnergyDrift { .. }), "{b}");
            assert!(b.step > 0 && b.t > 0.0);
            assert!(b.to_string().contains("smaller time step"), "{b}");
        }
        other => panic!("expected a blow-up, got {other:?}"),
    }
}

#[test]
fn bad_parameters_are_named() {
    let mut spec = small_model_a(0.1, Method::Rk4, 1e-3);
    spec.dt = f64::NAN;
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("`dt`"), "{err}");
    spec.dt = -1.0;
    assert!(spec.build().unwrap_err().to_string().contains("`dt`"));
    let spec = small_model_a(0.1, Method::Respa { inner: 0 }, 1e-3);
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("`integrator.respa.inner`"), "{err}");
    let mut spec = small_model_a(0.1, Method::Rk4, 1e-3);
    spec.bodies[0].lattice = LatticeSpec::TriangularDisk { radius_over_d0: -2.0, theta: 0.0 };
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("bodies[0].lattice") && err.contains("radius"), "{err}");
    let mut spec = small_model_a(0.1, Method::Rk4, 1e-3);
    spec.bodies[0].position = [0.0, 0.5];
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("overlap"), "{err}");
    let mut spec = presets::oblique_ch4(0.5, 0.1, 200, 300, 0.03, 3);
    spec.bodies[0].position = [0.0, 0.9];
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("interactions[0]"), "{err}");
    let mut spec = presets::oblique_ch4(0.5, 0.1, 2, 300, 0.03, 3);
    spec.bodies[0].lattice = LatticeSpec::RandomDisk {
        n: 2,
        radius: 1.0,
        sampling: Default::default(),
        roughness: 0.0,
        roughness_mode: Default::default(),
        roughness_draw: Default::default(),
        roughness_seed: None,
        options: Default::default(),
    };
    let err = spec.build().unwrap_err().to_string();
    assert!(err.contains("bodies[0].lattice"), "{err}");
    let bad = r#"{"bodies": [], "integrator": "rk4", "dt": 1e-3, "stop": {"t_max": 1}, "colour": 3}"#;
    let err = SceneSpec::from_json(bad).unwrap_err().to_string();
    assert!(err.contains("colour"), "{err}");
}

#[test]
fn scene_json_round_trips() {
    let spec = presets::oblique_ch4(0.7, 0.1, 400, 400, 0.03, 9);
    let text = serde_json::to_string(&spec).unwrap();
    assert_eq!(SceneSpec::from_json(&text).unwrap(), spec);
}

#[test]
fn oblique_impact_gives_finite_e_beta_mu_and_conserves_momentum_of_the_pair() {
    let spec = presets::oblique_ch4(45f64.to_radians(), 0.1, 300, 500, 0.03, 5);
    let mut sim = spec.build().unwrap();
    let rec = run_impact(&mut sim, "disk", &spec.stop, every(100)).unwrap();
    let (e, beta, mu) = (rec.e.unwrap(), rec.beta.unwrap(), rec.mu.unwrap());
    assert!(e > 0.2 && e < 1.5, "e = {e}");
    assert!(beta > -1.5 && beta < 1.0, "beta = {beta}");
    assert!(mu > 0.0 && mu < 1.0, "mu = {mu}");
    assert!(rec.max_energy_error < 1e-2, "energy error {}", rec.max_energy_error);
}

#[test]
fn ensembles_do_not_depend_on_the_thread_count() {
    let specs: Vec<SceneSpec> = (0..4).map(|k| presets::oblique_ch4(0.6, 0.1, 150, 300, 0.03, 100 + k)).collect();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| ensemble::run_impacts(&specs, "disk", every(1000)))
    };
    let (a, b) = (run(1), run(2));
    for (x, y) in a.iter().zip(&b) {
        let (x, y) = (x.as_ref().unwrap(), y.as_ref().unwrap());
        assert_eq!(x.e.unwrap().to_bits(), y.e.unwrap().to_bits());
        assert_eq!(x.beta.unwrap().to_bits(), y.beta.unwrap().to_bits());
        assert_eq!(x.steps, y.steps);
    }
    // Different seeds give different lattices, hence different answers.
    assert_ne!(a[0].as_ref().unwrap().e, a[1].as_ref().unwrap().e);
}

/// A run shorter than the energy-check interval (200 steps) used to return e from a state
/// whose energy had grown 40-fold (RK4 at Δt = 1.2 √(m/κ), found by
/// `examples/stability_limits.rs`): the final state must pass the checks too.
#[test]
fn a_short_unstable_run_is_caught_at_its_end() {
    let scene = restitution::scene::presets::model_a(0.1, std::f64::consts::PI / 72.0, 100.0, 10.0, Method::Rk4, 0.12);
    match restitution::harness::Job::impact(scene).run() {
        Err(SimError::BlowUp(_)) => {}
        Ok((o, _)) => panic!("returned numbers with energy error {:?}", o.get("energy_error")),
        Err(e) => panic!("unexpected error {e}"),
    }
}
