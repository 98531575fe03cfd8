//! The fused steppers (zeroing and inverse-mass scaling folded into the kick and drift
//! passes, `Stepper::set_fused`) and the AVX spring pass give the same bits as the separate
//! passes and the SSE2 pass: on random networks with unequal masses, fixed coordinates, a
//! potential wall and quartic springs (property test), and on the two benchmark scenes with
//! their surface contact.

use proptest::prelude::*;
use restitution::bench::{model_a_scene, oblique_scene};
use restitution::forces::{DashpotMode, Kernel, Model, PotentialWall, SpringLaw, Springs};
use restitution::integrate::{Method, State, Stepper};
use restitution::scene::Sim;

/// A random network of `n` points near a wall: each point bonded to its next three.
fn network(n: usize, seed: u64, kb: f64) -> (Model, State) {
    let mut r = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut rnd = move || {
        r = r.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((r >> 11) as f64) / ((1u64 << 53) as f64)
    };
    let mut s = State::zeros(n);
    for i in 0..n {
        s.set_pos(i, [0.3 * i as f64 + 0.05 * rnd(), 0.2 + 0.3 * rnd()]);
        s.set_vel(i, [rnd() - 0.5, -rnd()]);
    }
    let mut springs = Springs::new(n, DashpotMode::Full);
    for i in 0..n {
        for j in i + 1..(i + 4).min(n) {
            let rest = 0.3 * (j - i) as f64 * (0.9 + 0.2 * rnd());
            springs.push(i as u32, j as u32, rest, SpringLaw { ka: 20.0 + 10.0 * rnd(), kb, eta: 0.0 });
        }
    }
    let mass: Vec<f64> = (0..n).map(|_| 0.5 + rnd()).collect();
    let fixed: Vec<bool> = (0..n).map(|i| i == 0).collect();
    let mut m = Model::new(mass, &fixed, springs);
    m.fix_coordinate(2 * (n - 1) + 1);
    m.walls.push(PotentialWall { a0: 50.0, v0: 0.05, y_wall: 0.0, points: (0..n as u32).collect() });
    (m, s)
}

fn bits(s: &State) -> Vec<u64> {
    s.q.iter().chain(&s.v).chain([&s.t]).map(|x| x.to_bits()).collect()
}

const METHODS: [Method; 4] = [Method::VelocityVerlet, Method::ForestRuth, Method::Pefrl, Method::Rk4];

proptest! {
    #![proptest_config(ProptestConfig { rng_seed: proptest::test_runner::RngSeed::Fixed(20041), ..ProptestConfig::with_cases(64) })]
    #[test]
    fn fused_steps_equal_separate_passes_bit_for_bit(
        seed in 1u64..u64::MAX, n in 2usize..23, quartic in any::<bool>(), method_ix in 0usize..4
    ) {
        let method = METHODS[method_ix];
        let kb = if quartic { 40.0 } else { 0.0 };
        let (mut m1, mut s1) = network(n, seed, kb);
        let (mut m2, mut s2) = network(n, seed, kb);
        m2.springs.set_kernel(Kernel::Sse2);
        let mut fused = Stepper::new(method, n);
        let mut plain = Stepper::new(method, n);
        plain.set_fused(false);
        for step in 0..60 {
            fused.step(&mut m1, &mut s1, 4e-3).unwrap();
            plain.step(&mut m2, &mut s2, 4e-3).unwrap();
            prop_assert_eq!(bits(&s1), bits(&s2), "{} step {}", method, step);
            prop_assert_eq!(m1.last_interaction(), m2.last_interaction());
        }
    }
}

fn compare_scenes(build: impl Fn(Method) -> Sim, methods: &[Method], steps: usize) {
    for &method in methods {
        let mut a = build(method);
        let mut b = build(method);
        b.stepper.set_fused(false);
        b.model.springs.set_kernel(Kernel::Sse2);
        assert!(a.stepper.fused() && !b.stepper.fused());
        let mut touched = false;
        for step in 0..steps {
            a.advance().unwrap();
            b.advance().unwrap();
            touched |= a.model.last_interaction().active > 0 || a.model.last_interaction().force[1] != 0.0;
            assert_eq!(bits(&a.state), bits(&b.state), "{method} step {step}");
        }
        assert!(touched, "{method}: the scene never touched its wall, so the test checks less than it says");
    }
}

#[test]
fn the_model_a_benchmark_scene_steps_identically() {
    compare_scenes(|m| model_a_scene(m).unwrap(), &METHODS, 150);
}

#[test]
fn the_disk_wall_benchmark_scene_steps_identically() {
    compare_scenes(|m| oblique_scene(m).unwrap(), &[Method::VelocityVerlet, Method::ForestRuth], 1500);
}
