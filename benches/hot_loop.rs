//! `cargo bench`: the hot loop (spring pass, whole steps) on the two benchmark networks.
//! The same cases, with ns per spring and point-steps per second, are printed by
//! `restitution bench [--json]`.

use restitution::bench::{model_a_scene, oblique_scene};
use restitution::forces::Kernel;
use restitution::integrate::Method;

fn main() {
    divan::main();
}

const METHODS: [Method; 3] = [Method::VelocityVerlet, Method::ForestRuth, Method::Rk4];

const KERNELS: [&str; 3] = ["scalar", "sse2", "avx"];

/// Spring forces of the 1459-point model-A disk (4236 springs), one pass, per kernel (same bits;
/// `Avx` runs the SSE2 pass on a CPU without AVX).
#[divan::bench(args = KERNELS)]
fn spring_pass_model_a(bencher: divan::Bencher, kernel: &str) {
    let kernel = match kernel {
        "scalar" => Kernel::Scalar,
        "sse2" => Kernel::Sse2,
        _ => Kernel::Avx,
    };
    let sim = model_a_scene(Method::VelocityVerlet).expect("scene");
    let n = sim.state.len();
    let mut f = vec![0.0; 2 * n];
    bencher.counter(divan::counter::ItemsCount::new(sim.model.springs.len())).bench_local(|| {
        f.fill(0.0);
        sim.model.springs.add_forces_with(kernel, &sim.state.q, &mut f);
        divan::black_box(&f);
    });
}

/// One velocity Verlet step of the model-A scene with the fused passes (true) and with the
/// separate passes and the SSE2 kernel (false, the previous path; same bits).
#[divan::bench(args = [true, false])]
fn step_model_a_fused(bencher: divan::Bencher, fused: bool) {
    let mut sim = model_a_scene(Method::VelocityVerlet).expect("scene");
    sim.stepper.set_fused(fused);
    sim.model.springs.set_kernel(if fused { Kernel::Auto } else { Kernel::Sse2 });
    let n = sim.state.len();
    bencher.counter(divan::counter::ItemsCount::new(n)).bench_local(|| sim.advance().expect("stable"));
}

/// Spring forces of the 1600 + 1600 random disk–wall scene, one pass.
#[divan::bench]
fn spring_pass_random(bencher: divan::Bencher) {
    let sim = oblique_scene(Method::VelocityVerlet).expect("scene");
    let n = sim.state.len();
    let mut f = vec![0.0; 2 * n];
    bencher.counter(divan::counter::ItemsCount::new(sim.model.springs.len())).bench_local(|| {
        f.fill(0.0);
        let s = &sim.state;
        sim.model.springs.add_forces(&s.q, &s.v, &mut f);
        divan::black_box(&f);
    });
}

/// One whole step of the model-A scene (springs + wall + integrator), per method.
#[divan::bench(args = METHODS)]
fn step_model_a(bencher: divan::Bencher, method: Method) {
    let mut sim = model_a_scene(method).expect("scene");
    let n = sim.state.len();
    bencher.counter(divan::counter::ItemsCount::new(n)).bench_local(|| sim.advance().expect("stable"));
}

/// One whole step of the random disk–wall scene (springs + contact + integrator), per method.
#[divan::bench(args = METHODS)]
fn step_random(bencher: divan::Bencher, method: Method) {
    let mut sim = oblique_scene(method).expect("scene");
    let n = sim.state.len();
    bencher.counter(divan::counter::ItemsCount::new(n)).bench_local(|| sim.advance().expect("stable"));
}
