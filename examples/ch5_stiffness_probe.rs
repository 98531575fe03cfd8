//! Ch. 5's soft-wall scene (fig5_02) with every spring constant multiplied by a factor F, under
//! both rules for folded wall surfaces (`FoldRule`): does the scene complete, and does e exceed 1?
//!
//! F = 1 is the crate's bond-length reading (k = k_a m c²/ℓ², measured E ≈ 390 m c²/R² in
//! fig4_03); F ≈ 24.3 scales the measured E to the dissertation's 9.54·10³ m c²/R² (REPORT.md,
//! `random_lattice_ka_units`). The step is scaled by 1/√F, so ω Δt stays that of the cases.
//! Prints one tab-separated line per impact (or its error).
//!
//! `cargo run --release --example ch5_stiffness_probe -- [F] [seeds] [rule] [psi1 ...]`
//! (defaults 24.3, 2, facing, Ψ₁ = 0.5 1 2 3 4.5 6 8; rule `nearest`, `facing` or `both`).
//! `CH5_PROBE_DT=<Δt>` in the environment replaces the scaled step 10⁻³/√F R/c (for paired
//! step-size comparisons on the same lattices); `CH5_PROBE_WALL=<k_a^(w)/k_a^(d)>` replaces the soft
//! wall's 0.01 (10 is fig5_05's hard wall); `CH5_PROBE_SEED0=<s>` starts the seeds at s instead of
//! 1000 (sample k of the cases is seed 1000 + k).

use restitution::forces::FoldRule;
use restitution::integrate::Method;
use restitution::scene::{presets, run_impact, RunOptions};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| {
        a.get(i).map_or(d, |s| s.parse().unwrap_or_else(|_| panic!("argument {i}: `{s}` is not a number")))
    };
    let (factor, seeds) = (num(0, 24.3), num(1, 2.0) as u64);
    assert!(factor.is_finite() && factor > 0.0, "F must be finite and > 0, got {factor}");
    let rules: Vec<FoldRule> = match a.get(2).map_or("facing", String::as_str) {
        "nearest" => vec![FoldRule::Nearest],
        "facing" => vec![FoldRule::Facing],
        "both" => vec![FoldRule::Nearest, FoldRule::Facing],
        other => panic!("rule must be nearest, facing or both, got `{other}`"),
    };
    let psi: Vec<f64> = if a.len() > 3 {
        a[3..].iter().map(|s| s.parse().unwrap_or_else(|_| panic!("Ψ₁ `{s}` is not a number"))).collect()
    } else {
        vec![0.5, 1.0, 2.0, 3.0, 4.5, 6.0, 8.0]
    };
    /// An optional number from the environment variable `name`.
    fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
        std::env::var(name).ok().map(|s| s.parse().unwrap_or_else(|_| panic!("{name}: `{s}` is not a number")))
    }
    let (seed0, wall, dt): (u64, f64, Option<f64>) =
        (env("CH5_PROBE_SEED0").unwrap_or(1000), env("CH5_PROBE_WALL").unwrap_or(0.01), env("CH5_PROBE_DT"));
    println!("F\trule\tpsi1\tseed\te\tbeta\tmu\tcom_y_min\tt_contact\tmax_energy_error\tcpu_s");
    for &rule in &rules {
        for &p in &psi {
            for seed in seed0..seed0 + seeds {
                let mut spec = presets::oblique_ch5(p.atan(), 0.1, 800, 4000, wall, 0.03, seed);
                spec.integrator = Method::VelocityVerlet;
                spec.dt = 1e-3;
                let mut spec = presets::with_folds(presets::stiffened(spec, factor), rule);
                spec.dt = dt.unwrap_or(spec.dt);
                let start = std::time::Instant::now();
                let out = spec.build().map_err(|e| e.to_string()).and_then(|mut sim| {
                    let rec =
                        run_impact(&mut sim, "disk", &spec.stop, RunOptions::default()).map_err(|e| e.to_string())?;
                    Ok((rec, sim))
                });
                let cpu = start.elapsed().as_secs_f64();
                let name = if rule == FoldRule::Nearest { "nearest" } else { "facing" };
                match out {
                    Ok((r, _)) => {
                        let f = |v: Option<f64>| v.map_or("nan".to_string(), |v| format!("{v:.4}"));
                        let y_min = r.trace.com.iter().map(|c| c[1]).fold(f64::INFINITY, f64::min);
                        let t_c = r.timing.as_ref().map_or(f64::NAN, |t| t.end - t.start);
                        println!(
                            "{factor}\t{name}\t{p}\t{seed}\t{}\t{}\t{}\t{y_min:.3}\t{t_c:.2}\t{:.1e}\t{cpu:.1}",
                            f(r.e),
                            f(r.beta),
                            f(r.mu),
                            r.max_energy_error
                        );
                    }
                    Err(e) => println!("{factor}\t{name}\t{p}\t{seed}\terror: {e}"),
                }
            }
        }
    }
}
