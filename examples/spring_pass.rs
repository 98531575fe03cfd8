//! Times the spring pass of the 1459-point model-A disk with one kernel, for profilers:
//! `cargo run --release --example spring_pass -- avx 20000` (kernels: scalar, sse2, avx).

use restitution::bench::model_a_scene;
use restitution::forces::Kernel;
use restitution::integrate::Method;

fn main() {
    let mut args = std::env::args().skip(1);
    let kernel = match args.next().as_deref() {
        Some("scalar") => Kernel::Scalar,
        Some("sse2") => Kernel::Sse2,
        _ => Kernel::Avx,
    };
    let passes: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let sim = model_a_scene(Method::VelocityVerlet).expect("scene");
    let mut f = vec![0.0; sim.state.q.len()];
    let t = std::time::Instant::now();
    for _ in 0..passes {
        f.fill(0.0);
        sim.model.springs.add_forces_with(kernel, &sim.state.q, &mut f);
    }
    let ns = t.elapsed().as_secs_f64() * 1e9 / (passes as f64 * sim.model.springs.len() as f64);
    println!("{} {ns:.3} ns per spring ({})", kernel.resolve().name(), f.iter().sum::<f64>());
}
