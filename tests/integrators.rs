//! Integrator properties on small spring networks built by hand (no lattice builder):
//! momentum conservation, energy error shrinking at the scheme's order, time
//! reversibility of the symplectic schemes, frame invariance of the spring forces.

use proptest::prelude::*;
use restitution::forces::{DashpotMode, Model, SpringLaw, Springs};
use restitution::integrate::{Dynamics, Method, State, Stepper};

/// A ring of `n` points joined to their first and second neighbours, randomly perturbed.
fn ring(n: usize, seed: u64, kb: f64) -> (Model, State) {
    let mut s = State::zeros(n);
    let mut r = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut rnd = move || {
        r = r.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((r >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
    };
    let mut springs = Springs::new(n, DashpotMode::Full);
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    for i in 0..n {
        for step in [1, 2] {
            let j = (i + step) % n;
            let (a, b) = (i.min(j), i.max(j));
            let d = ((pts[a][0] - pts[b][0]).powi(2) + (pts[a][1] - pts[b][1]).powi(2)).sqrt();
            springs.push(a as u32, b as u32, d, SpringLaw { ka: 50.0, kb, eta: 0.0 });
        }
    }
    for i in 0..n {
        s.set_pos(i, [pts[i][0] + 0.05 * rnd(), pts[i][1] + 0.05 * rnd()]);
        s.set_vel(i, [0.3 * rnd(), 0.3 * rnd()]);
    }
    let model = Model::new(vec![1.0; n], &vec![false; n], springs);
    (model, s)
}

fn run(method: Method, model: &mut Model, s: &mut State, dt: f64, steps: usize) {
    let mut st = Stepper::new(method, s.len());
    for _ in 0..steps {
        st.step(model, s, dt).unwrap();
    }
}

fn momentum(s: &State) -> [f64; 2] {
    [s.v.iter().step_by(2).sum(), s.v.iter().skip(1).step_by(2).sum()]
}

/// Largest relative energy error over a run of total time `t_end`.
fn energy_error(method: Method, dt: f64, t_end: f64) -> f64 {
    let (mut m, mut s) = ring(12, 7, 3.0);
    let e0 = m.energy(&s).unwrap();
    let mut st = Stepper::new(method, s.len());
    let mut worst: f64 = 0.0;
    let steps = (t_end / dt).round() as usize;
    for _ in 0..steps {
        st.step(&mut m, &mut s, dt).unwrap();
        worst = worst.max(((m.energy(&s).unwrap() - e0) / e0).abs());
    }
    worst
}

#[test]
fn energy_error_shrinks_at_the_order_of_each_scheme() {
    for method in Method::ALL {
        let dt = match method {
            Method::VelocityVerlet => 4e-3,
            _ => 1.6e-2,
        };
        let e1 = energy_error(method, dt, 2.0);
        let e2 = energy_error(method, dt / 2.0, 2.0);
        let order = (e1 / e2).log2();
        let p = method.order() as f64;
        // Symplectic schemes' bounded energy error scales as dt^p. RK4's energy error per
        // unit time scales as dt^5 for near-harmonic motion (|R(iωh)|² = 1 − (ωh)⁶/72),
        // so the assertion is "at least order p" and "not far above p + 1".
        assert!(
            order > p - 0.5 && order < p + 1.5,
            "{method}: energy errors {e1:.3e} -> {e2:.3e} give order {order:.2}, expected {p}"
        );
    }
}

/// Largest position error at t_end against a run with dt/16.
fn trajectory_error(method: Method, dt: f64, t_end: f64) -> f64 {
    let go = |h: f64| {
        let (mut m, mut s) = ring(12, 3, 3.0);
        run(method, &mut m, &mut s, h, (t_end / h).round() as usize);
        s
    };
    let (a, r) = (go(dt), go(dt / 16.0));
    a.q.iter().zip(&r.q).map(|(a, r)| (a - r).abs()).fold(0.0, f64::max)
}

#[test]
fn trajectory_error_shrinks_at_the_order_of_each_scheme() {
    for method in Method::ALL {
        let dt = if method == Method::VelocityVerlet { 4e-3 } else { 1.6e-2 };
        let (e1, e2) = (trajectory_error(method, dt, 1.024), trajectory_error(method, dt / 2.0, 1.024));
        let order = (e1 / e2).log2();
        let p = method.order() as f64;
        assert!((order - p).abs() < 0.5, "{method}: errors {e1:.3e} -> {e2:.3e} give order {order:.2}, expected {p}");
    }
}

#[test]
fn pefrl_is_more_accurate_than_forest_ruth_at_equal_cost() {
    // Equal force evaluations: PEFRL (4/step) at 4/3 the step of Forest–Ruth (3/step).
    let fr = energy_error(Method::ForestRuth, 1.2e-2, 2.0);
    let pe = energy_error(Method::Pefrl, 1.6e-2, 2.0);
    assert!(pe < fr, "PEFRL {pe:.3e} vs Forest–Ruth {fr:.3e}");
}

proptest! {
    // A fixed seed: the same cases on every run and thread count.
    #![proptest_config(ProptestConfig { rng_seed: proptest::test_runner::RngSeed::Fixed(20041), ..ProptestConfig::with_cases(24) })]

    #[test]
    fn momentum_is_conserved_without_walls(seed in 0u64..1000, m in 0usize..4, kb in 0.0f64..20.0) {
        let method = Method::ALL[m];
        let (mut model, mut s) = ring(10, seed, kb);
        let p0 = momentum(&s);
        run(method, &mut model, &mut s, 5e-3, 200);
        let p1 = momentum(&s);
        prop_assert!((p1[0] - p0[0]).abs() < 1e-12 && (p1[1] - p0[1]).abs() < 1e-12, "{method}: {p0:?} -> {p1:?}");
    }

    #[test]
    fn symplectic_schemes_are_time_reversible(seed in 0u64..1000, m in 1usize..4) {
        let method = Method::ALL[m];
        let (mut model, mut s) = ring(10, seed, 2.0);
        let s0 = s.clone();
        run(method, &mut model, &mut s, 5e-3, 300);
        for v in s.v.iter_mut() { *v = -*v; }
        run(method, &mut model, &mut s, 5e-3, 300);
        for k in 0..s.dim() {
            prop_assert!((s.q[k] - s0.q[k]).abs() < 1e-10 && (s.v[k] + s0.v[k]).abs() < 1e-10);
        }
    }

    #[test]
    fn spring_forces_are_invariant_under_translation_and_rotation(
        seed in 0u64..1000, tx in -5.0f64..5.0, ty in -5.0f64..5.0, th in 0.0f64..6.3, kb in 0.0f64..20.0
    ) {
        let (mut model, s) = ring(9, seed, kb);
        let n = s.len();
        let mut a = vec![0.0; 2 * n];
        model.accelerations(0.0, &s, &mut a).unwrap();
        let (c, sn) = (th.cos(), th.sin());
        let mut r = s.clone();
        for i in 0..n {
            let [x, y] = s.pos(i);
            r.set_pos(i, [c * x - sn * y + tx, sn * x + c * y + ty]);
        }
        let mut a2 = vec![0.0; 2 * n];
        model.accelerations(0.0, &r, &mut a2).unwrap();
        for i in 0..n {
            let (ax, ay) = (a[2 * i], a[2 * i + 1]);
            let (ex, ey) = (c * ax - sn * ay, sn * ax + c * ay);
            let (bx, by) = (a2[2 * i], a2[2 * i + 1]);
            prop_assert!((bx - ex).abs() < 1e-9 * (1.0 + ex.abs()) && (by - ey).abs() < 1e-9 * (1.0 + ey.abs()));
        }
    }
}

/// ẍ = −ω_s² x − ω_f² x on one coordinate, split into a slow (ω_s = 1) and a fast (ω_f = 10)
/// part for r-RESPA.
struct TwoScale;

impl Dynamics for TwoScale {
    fn accelerations(&mut self, _t: f64, s: &State, a: &mut [f64]) -> Result<(), restitution::error::Fault> {
        a[0] = -101.0 * s.q[0];
        Ok(())
    }
    fn slow_accelerations(&mut self, _t: f64, s: &State, a: &mut [f64]) -> Result<(), restitution::error::Fault> {
        a[0] = -s.q[0];
        Ok(())
    }
    fn fast_accelerations(&mut self, _t: f64, s: &State, a: &mut [f64]) -> Result<(), restitution::error::Fault> {
        a[0] = -100.0 * s.q[0];
        Ok(())
    }
}

/// Largest relative energy error of `method` on [`TwoScale`] over `steps` steps of `h`.
fn two_scale_energy_error(method: Method, h: f64, steps: usize) -> f64 {
    let mut s = State::with_dim(1);
    s.q[0] = 1.0;
    let energy = |s: &State| 0.5 * s.v[0] * s.v[0] + 0.5 * 101.0 * s.q[0] * s.q[0];
    let e0 = energy(&s);
    let mut st = Stepper::with_dim(method, 1);
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        st.step(&mut TwoScale, &mut s, h).unwrap();
        worst = worst.max(((energy(&s) - e0) / e0).abs());
    }
    worst
}

/// r-RESPA takes the step the slow force allows: at h = 0.22 (ω h = 2.2 for the whole force,
/// beyond velocity Verlet's limit of 2) velocity Verlet blows up, while r-RESPA with 10 fast
/// substeps (ω_f h/10 = 0.22) keeps the energy within a few per cent, and converges at
/// second order in h.
#[test]
fn respa_steps_past_the_fast_force_limit() {
    let vv = two_scale_energy_error(Method::VelocityVerlet, 0.22, 400);
    let respa = two_scale_energy_error(Method::Respa { inner: 10 }, 0.22, 400);
    assert!(vv > 10.0, "velocity Verlet should blow up at ω h = 2.2, energy error {vv}");
    assert!(respa < 0.05, "r-RESPA energy error {respa}");
    let (coarse, fine) = (
        two_scale_energy_error(Method::Respa { inner: 10 }, 0.02, 2000),
        two_scale_energy_error(Method::Respa { inner: 10 }, 0.01, 4000),
    );
    let order = (coarse / fine).log2();
    assert!((1.7..2.3).contains(&order), "r-RESPA energy error order {order} ({coarse:e} → {fine:e})");
}

/// Without walls or contacts a spring network has no fast force, and r-RESPA is velocity
/// Verlet whatever its substeps (to rounding).
#[test]
fn respa_without_fast_forces_is_velocity_verlet() {
    let (mut m1, mut s1) = ring(10, 3, 2.0);
    let (mut m2, mut s2) = ring(10, 3, 2.0);
    run(Method::VelocityVerlet, &mut m1, &mut s1, 0.01, 300);
    run(Method::Respa { inner: 3 }, &mut m2, &mut s2, 0.01, 300);
    let d = s1.q.iter().zip(&s2.q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(d < 1e-12, "largest position difference {d:e}");
}

#[test]
fn respa_names_parse_and_print() {
    assert_eq!(Method::parse("respa3"), Some(Method::Respa { inner: 3 }));
    assert_eq!(Method::parse("respa0"), None);
    assert_eq!(Method::Respa { inner: 4 }.to_string(), "respa4");
    let json = serde_json::to_string(&Method::Respa { inner: 2 }).unwrap();
    assert_eq!(serde_json::from_str::<Method>(&json).unwrap(), Method::Respa { inner: 2 });
}
