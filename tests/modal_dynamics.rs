//! Model B dynamics (Eq 2.2–2.3): quadrature convergence, energy conservation, e(v) against
//! the trend of Fig 2.2, typed failures, Gibbs sampling (Ch. 2.1.3), thread-count
//! independence of thermal ensembles, convergence series (1/√N, 1/(a_0 R)) and the
//! compression under g (Fig 2.4). Units: R, c, M (see `restitution::modal::dynamics`).
//!
//! `cargo test --release --test modal_dynamics` (the ignored test prints the N = 1189 numbers).

use restitution::error::{Fault, SimError};
use restitution::integrate::Method;
use restitution::modal::*;

fn n437() -> ModalSystem {
    ModalSystem::new(&ModelB::n437()).unwrap()
}

/// The midpoint quadrature of the wall integral (Eq 2.3) converges spectrally in P: at
/// v = 0.2 c (the widest contact of Fig 2.2), e for P = 16 … 256 points on (−π/2, π/2).
/// Measured (N = 437): P = 16: 0.892376, 24: 0.885601, 32: 0.887510, 48: 0.887290,
/// 64: 0.887319, 128 … 1600: 0.887301 (equal to 10⁻⁶); the default P = 208.
#[test]
fn quadrature_convergence() {
    let pts = [16, 32, 64, 128, 256];
    let s = cor_vs_points(&ModelB::n437(), &ImpactRun::at(0.2), &pts).unwrap();
    for p in &s {
        eprintln!("P = {:4}: e = {:.7}  F_max = {:.5}  energy error {:.1e}", p.param, p.e, p.max_force, p.energy_error);
    }
    let reference = s[4].e;
    let err: Vec<f64> = s.iter().map(|p| (p.e - reference).abs()).collect();
    assert!(err[0] > 1e-3, "16 points should not resolve the contact: {err:?}");
    assert!(err[1] < err[0] && err[2] < err[1], "{err:?}");
    assert!(err[2] < 1e-4 && err[3] < 1e-6, "{err:?}");
    // The default P agrees with the 256-point rule.
    let d = n437().impact(&ImpactRun::at(0.2)).unwrap();
    assert!((d.e - reference).abs() < 1e-6, "{} vs {reference}", d.e);
}

/// Energy over an impact (Forest–Ruth, Δt = 5·10⁻³ R/c): relative drift ≤ 10⁻⁴, and the
/// energy balance e² + E_int/(M v²/2) = 1 after separation; e decreases with v (Fig 2.2)
/// and is close to 1 at 0.1 c. Measured (N = 437): e = 0.991869, 0.978967, 0.949150,
/// 0.887301 at v = 0.01, 0.05, 0.1, 0.2 c; energy errors 3·10⁻¹¹ … 4·10⁻⁵.
#[test]
fn energy_and_cor_trend() {
    let sys = n437();
    let vs = [0.01, 0.05, 0.1, 0.2];
    let mut es = vec![];
    for v in vs {
        let r = sys.impact(&ImpactRun::at(v)).unwrap();
        let balance = r.e * r.e + r.internal_energy_after / (0.5 * v * v) - 1.0;
        eprintln!(
            "v = {v}: e = {:.6}, t_c = {:.3} R/c, F_max = {:.4}, E_int = {:.3e}, energy error {:.1e}, balance {:.1e}",
            r.e, r.contact_time, r.max_force, r.internal_energy_after, r.energy_error, balance
        );
        assert!(r.energy_error < 1e-4, "v = {v}: {}", r.energy_error);
        assert!(balance.abs() < 1e-5, "v = {v}: {balance}");
        assert!(r.e < 1.0 && r.internal_energy_after > 0.0);
        es.push(r.e);
    }
    assert!(es.windows(2).all(|w| w[1] < w[0]), "e must decrease with v: {es:?}");
    assert!(es[2] > 0.93 && es[2] < 0.97, "e(0.1c) = {}", es[2]);
    assert!(es[0] > 0.98, "e(0.01c) = {}", es[0]);
}

/// Time-step and integrator independence at v = 0.2 c: Forest–Ruth at Δt and Δt/2 and PEFRL
/// agree to 10⁻⁵ in e; PEFRL's energy error is smaller.
#[test]
fn time_step_convergence() {
    let run = ImpactRun::at(0.2);
    let fr = n437().impact(&run).unwrap();
    let half = ModalSystem::new(&ModelB { dt: 2.5e-3, ..ModelB::n437() }).unwrap().impact(&run).unwrap();
    let pe = ModalSystem::new(&ModelB { method: Method::Pefrl, ..ModelB::n437() }).unwrap().impact(&run).unwrap();
    eprintln!(
        "FR: {} ({:.1e}), FR dt/2: {} ({:.1e}), PEFRL: {} ({:.1e})",
        fr.e, fr.energy_error, half.e, half.energy_error, pe.e, pe.energy_error
    );
    assert!((fr.e - half.e).abs() < 1e-5 && (pe.e - half.e).abs() < 1e-5);
    assert!(half.energy_error < fr.energy_error / 4.0);
    assert!(pe.energy_error < fr.energy_error);
}

/// The trace is consistent: the impulse ∫F_tot dt equals the momentum change M(v + v').
#[test]
fn trace_impulse_is_momentum_change() {
    let r = n437().impact(&ImpactRun::at(0.05)).unwrap();
    assert_eq!(r.trace.len() as u64, r.steps + 1);
    let impulse: f64 = r.trace.windows(2).map(|w| 0.5 * (w[0].f_tot + w[1].f_tot) * (w[1].t - w[0].t)).sum();
    let dp = r.v_in + r.v_out;
    assert!((impulse / dp - 1.0).abs() < 1e-4, "impulse {impulse} vs {dp}");
    // Peak compression where ẏ_0 changes sign; contact time of order π R/c √ln(4c/v) (Ch. 2.2.1).
    let k = r.trace.iter().position(|p| p.v0 > 0.0).unwrap();
    assert!((r.trace[k].h - r.max_compression).abs() < 1e-4);
    // The disk's own compression is positive in contact and below the approach h plus the
    // wall offset; ≈ 0 before, and after only the residual vibration of the rim (E_int).
    let hd = r.trace.iter().map(|p| p.h_disk).fold(f64::NEG_INFINITY, f64::max);
    eprintln!("v = 0.05: h_max = {:.5}, h_disk max = {hd:.5}, F_max = {:.5}", r.max_compression, r.max_force);
    let end = r.trace.last().unwrap().h_disk;
    eprintln!("h_disk at the start {:.2e}, at the end {end:.2e}", r.trace[0].h_disk);
    assert!(hd > 0.0 && r.trace[0].h_disk.abs() < 1e-4 && end.abs() < 0.1 * hd);
    let quasi_static = std::f64::consts::PI * (4.0f64 / 0.05).ln().sqrt();
    assert!(r.contact_time > 0.5 * quasi_static && r.contact_time < 1.5 * quasi_static, "{}", r.contact_time);
}

/// Failures are typed errors, never numbers.
#[test]
fn failures_are_typed() {
    // A far too large step: energy drift or a non-finite force.
    let big = ModalSystem::new(&ModelB { dt: 0.1, ..ModelB::with_modes(10, 50) }).unwrap();
    match big.impact(&ImpactRun::at(0.1)) {
        Err(SimError::BlowUp(b)) => assert!(matches!(b.fault, Fault::EnergyDrift { .. } | Fault::NonFinite { .. })),
        other => panic!("expected a blow-up, got {other:?}"),
    }
    let small = ModalSystem::new(&ModelB::with_modes(10, 50)).unwrap();
    match small.impact(&ImpactRun { t_max: Some(0.2), ..ImpactRun::at(0.1) }) {
        Err(SimError::NoSeparation { touched, .. }) => assert!(!touched),
        other => panic!("expected no separation, got {other:?}"),
    }
    match small.impact(&ImpactRun { t_max: Some(3.0), ..ImpactRun::at(0.1) }) {
        Err(SimError::NoSeparation { touched, .. }) => assert!(touched),
        other => panic!("expected no separation, got {other:?}"),
    }
    assert!(matches!(small.impact(&ImpactRun::at(0.0)), Err(SimError::Param(_))));
    assert!(matches!(small.impact(&ImpactRun::at(f64::NAN)), Err(SimError::Param(_))));
    // A quadrature arc narrower than the contact.
    let narrow = ModalSystem::new(&ModelB { phi_max: 0.2, n_points: 64, ..ModelB::with_modes(10, 50) }).unwrap();
    match narrow.impact(&ImpactRun::at(0.1)) {
        Err(SimError::Param(p)) => assert_eq!(p.name, "phi_max"),
        other => panic!("expected a phi_max error, got {other:?}"),
    }
    // A bad step is refused when the system is built (every integrator is accepted since commit 97aaa2b5).
    assert!(matches!(ModalSystem::new(&ModelB { dt: -1e-3, ..ModelB::n437() }), Err(SimError::Param(_))));
    assert!(ModalSystem::new(&ModelB { method: Method::Rk4, ..ModelB::with_modes(10, 50) }).is_ok());
}

/// Gibbs states (Ch. 2.1.3): ⟨ω²Q²⟩ = ⟨Q̇²⟩ = T (M = 1) for every mode, to within the
/// sampling error of 4000 samples; the printed convention doubles both; reproducible.
#[test]
fn gibbs_sampling() {
    let omega = n437().basis.omega.clone();
    let (n, t) = (4000u64, 1e-8);
    for (conv, factor) in [(ThermalConvention::Gibbs, 1.0), (ThermalConvention::Printed, 2.0)] {
        let (mut sq, mut sv) = (vec![0.0; omega.len()], vec![0.0; omega.len()]);
        let (mut q, mut v) = (vec![0.0; omega.len()], vec![0.0; omega.len()]);
        for k in 0..n {
            gibbs_sample(&omega, t, conv, 42, k, &mut q, &mut v);
            for m in 0..omega.len() {
                sq[m] += (omega[m] * q[m]).powi(2) / (factor * t);
                sv[m] += v[m].powi(2) / (factor * t);
            }
        }
        // Each per-mode mean of z² has standard deviation √(2/n) ≈ 0.022; allow 5σ.
        let tol = 5.0 * (2.0 / n as f64).sqrt();
        for m in 0..omega.len() {
            assert!((sq[m] / n as f64 - 1.0).abs() < tol, "{conv:?} mode {m}: {}", sq[m] / n as f64);
            assert!((sv[m] / n as f64 - 1.0).abs() < tol, "{conv:?} mode {m}: {}", sv[m] / n as f64);
        }
        let all = (sq.iter().sum::<f64>() + sv.iter().sum::<f64>()) / (2 * n as usize * omega.len()) as f64;
        assert!((all - 1.0).abs() < 5.0 * (1.0 / (n as f64 * omega.len() as f64)).sqrt(), "{conv:?}: {all}");
    }
    let draw = |seed, k| {
        let (mut q, mut v) = (vec![0.0; omega.len()], vec![0.0; omega.len()]);
        gibbs_sample(&omega, t, ThermalConvention::Gibbs, seed, k, &mut q, &mut v);
        (q, v)
    };
    assert_eq!(draw(7, 3), draw(7, 3));
    assert_ne!(draw(7, 3), draw(7, 4));
    assert_ne!(draw(7, 3), draw(8, 3));
}

/// A thermal ensemble (T = 10⁻⁸ M c², Fig 2.6/2.7) gives identical results on 1 and 2 threads,
/// the samples differ, and their mean stays near the T = 0 value.
#[test]
fn thermal_ensemble_thread_independent() {
    let sys = ModalSystem::new(&ModelB::with_modes(15, 110)).unwrap();
    let run = ImpactRun { temperature: 1e-8, seed: 2004, trace_every: 0, ..ImpactRun::at(0.01) };
    let on = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| sys.impact_ensemble(&run, 6).unwrap())
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(one, two);
    let es: Vec<f64> = one.iter().map(|r| r.e).collect();
    assert!(es.windows(2).all(|w| w[0] != w[1]), "{es:?}");
    let cold = sys.impact(&ImpactRun { trace_every: 0, ..ImpactRun::at(0.01) }).unwrap().e;
    let (mean, sd) = cor_statistics(&one);
    eprintln!(
        "T = 1e-8: <e> = {mean:.6} ± {sd:.2e} (T = 0: {cold:.6}); E_int before {:.2e}",
        one[0].internal_energy_before
    );
    assert!(sd > 0.0 && (mean - cold).abs() < 0.05, "{mean} vs {cold}");
    // Equipartition of the sample: E_int ≈ N T (two quadratic terms of T/2 per mode).
    let eint: f64 = one.iter().map(|r| r.internal_energy_before).sum::<f64>() / 6.0;
    assert!((eint / (110.0 * 1e-8) - 1.0).abs() < 0.15, "{eint}");
}

/// Convergence series (Ch. 2.1.2): e grows with N towards the 1/√N extrapolation and falls
/// with a_0; small versions (measured N = 50, 110, 200: 0.94194, 0.94520, 0.94752 at 0.1 c).
#[test]
fn convergence_series() {
    let run = ImpactRun::at(0.1);
    let modes = cor_vs_modes(&ModelB::n437(), &run, &[(10, 50), (15, 110), (20, 200)]).unwrap();
    let (e_inf, slope) = extrapolate(&modes);
    eprintln!(
        "modes: {:?} → e_∞ = {e_inf:.5}, slope {slope:.4}",
        modes.iter().map(|p| (p.param, p.e)).collect::<Vec<_>>()
    );
    assert!(modes.windows(2).all(|w| w[1].e > w[0].e));
    assert!(e_inf > modes[2].e && slope < 0.0);
    let a0 = cor_vs_a0(&ModelB::with_modes(15, 110), &run, &[250.0, 500.0, 1000.0]).unwrap();
    eprintln!("a0: {:?}", a0.iter().map(|p| (p.param, p.e)).collect::<Vec<_>>());
    assert!(a0.windows(2).all(|w| w[1].e < w[0].e), "e should fall with a0");
    assert!(a0.iter().all(|p| p.energy_error < 1e-4));
}

/// Fig 2.4: under g = 0.01 c²/R the centre of mass oscillates about a compressed height,
/// undamped (amplitude in the first and second half equal to 2 %), energy conserved.
#[test]
fn compression_under_gravity_is_undamped() {
    let sys = n437();
    let c = sys.compression(&CompressionRun { t_end: 40.0, ..CompressionRun::fig_2_4(40.0) }).unwrap();
    let amp = |a: f64, b: f64| {
        let ys: Vec<f64> = c.trace.iter().filter(|p| p.t >= a && p.t < b).map(|p| p.y0).collect();
        let (lo, hi) = ys.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &y| (l.min(y), h.max(y)));
        (0.5 * (lo + hi), 0.5 * (hi - lo))
    };
    let ((m1, a1), (m2, a2)) = (amp(0.0, 20.0), amp(20.0, 40.0));
    eprintln!(
        "gap {:.4}: centre {m1:.5} ± {a1:.5}, then {m2:.5} ± {a2:.5}; energy error {:.1e}",
        c.gap, c.energy_error
    );
    assert!(c.energy_error < 1e-5);
    assert!(a1 > 0.01 && (a2 / a1 - 1.0).abs() < 0.02, "{a1} {a2}");
    assert!(m1 < 1.0 && (m1 - m2).abs() < 2e-3, "{m1} {m2}");
}

/// e(v) at N = 1189 (Fig 2.2's larger set); prints the numbers. ~5 s.
#[test]
#[ignore]
fn cor_n1189() {
    let sys = ModalSystem::new(&ModelB::n1189()).unwrap();
    for v in [0.01, 0.05, 0.1, 0.2] {
        let r = sys.impact(&ImpactRun { trace_every: 0, ..ImpactRun::at(v) }).unwrap();
        eprintln!(
            "N = 1189, v = {v}: e = {:.6}, energy error {:.1e}, t_c = {:.3}",
            r.e, r.energy_error, r.contact_time
        );
    }
}

/// The full series at 0.1 c (prints): N = 50 … 1189 and a_0 R = 125 … 2000 at N = 437. ~10 s.
/// Measured: N = 50, 110, 200, 437, 760, 1189: e = 0.941939, 0.945196, 0.947520, 0.949150,
/// 0.950092, 0.950577 (1/√N fit over N ≥ 200: e_∞ = 0.95273); a_0 R = 125, 250, 500, 1000,
/// 2000: e = 0.963998, 0.954580, 0.949150, 0.946394, 0.945701.
#[test]
#[ignore]
fn full_series() {
    let run = ImpactRun::at(0.1);
    let s = cor_vs_modes(&ModelB::n437(), &run, &[(10, 50), (15, 110), (20, 200), (30, 437), (40, 760), (50, 1189)])
        .unwrap();
    for p in &s {
        eprintln!("N = {:5}: 1/√N = {:.4}, e = {:.6}, energy error {:.1e}", p.param, p.x, p.e, p.energy_error);
    }
    eprintln!("1/√N fit over N ≥ 200: {:?}", extrapolate(&s[2..]));
    let s = cor_vs_a0(&ModelB::n437(), &run, &[125.0, 250.0, 500.0, 1000.0, 2000.0]).unwrap();
    for p in &s {
        eprintln!("a0 R = {:5}: 1/(a0 R) = {:.4}, e = {:.6}, energy error {:.1e}", p.param, p.x, p.e, p.energy_error);
    }
}
