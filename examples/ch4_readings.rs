//! A first, small paired probe of Ch. 4's unstated choices (`reproductions/shared/ch4.rs`,
//! "Readings of the text"; `scene::presets::SurfaceReading`): the Ch. 4 scene (1600 + 1600
//! points, v_n = 0.1 c, velocity Verlet at 10⁻³ R/c, as the pool of Figs 4.5–4.7) under the
//! literal reading, under the present one, and with each choice of the literal reading
//! switched alone to its present value.
//!
//! Every variant runs the same samples (common random numbers): sample s has seed
//! 1000 + s; under a fixed-lattice reading it uses lattice 500 + (s mod L) with the disk's
//! roughness drawn from seed 1000 + s. For each variant it prints, with standard errors over
//! the samples: e on cot γ ≥ 2.5, β on cot γ ≥ 2.5 (`beta0_plateau`'s estimator), β on
//! cot γ ≤ 1 (the sliding branch), and their paired differences from the literal reading;
//! the failed runs and the largest energy error.
//!
//! `cargo run --release --example ch4_readings -- [samples] [lattices] [tan,...] [variant,...]`
//! (default `-- 6 3 0.1,0.2,0.3,1,2`, every variant; names as printed, e.g.
//! `present,1+8 chain+vertex` — the literal reading always runs).

use rayon::prelude::*;
use restitution::forces::SpringEnds;
use restitution::harness::Job;
use restitution::lattice::{DiskOptions, RectSurface, RoughnessDraw, Sampling};
use restitution::scene::presets::{oblique_ch4_centred, SurfaceReading};

fn mean_se(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, (var / n).sqrt())
}

/// The variants: the literal reading, the present one, and each literal choice switched alone.
fn variants() -> Vec<(&'static str, SurfaceReading)> {
    let lit = SurfaceReading::literal_ch4(500);
    let p = SurfaceReading::PRESENT;
    let chain = SurfaceReading { wall_surface: RectSurface::Chain, ends: SpringEnds::Vertex, ..lit };
    vec![
        ("literal", lit),
        ("present", p),
        ("1 wall chain", SurfaceReading { wall_surface: RectSurface::Chain, ..lit }),
        ("2 ring+sliver", SurfaceReading { disk_options: DiskOptions::default(), ..lit }),
        ("3 redrawn rough", SurfaceReading { roughness_draw: RoughnessDraw::Redraw, ..lit }),
        ("4 uniform sampling", SurfaceReading { sampling: Sampling::Uniform, ..lit }),
        ("6 all redrawn", SurfaceReading { fixed_lattice: None, ..lit }),
        ("7 wall own unit", SurfaceReading { wall_own_unit: true, ..lit }),
        ("8 vertex ends", SurfaceReading { ends: SpringEnds::Vertex, ..lit }),
        // The wall's chain needs the vertex rule (with `normal` its short facets make the force
        // jump often enough to fail the energy check): the chain's effect, switched with it.
        ("1+8 chain+vertex", chain),
        ("present+hull wall", SurfaceReading { wall_surface: RectSurface::Hull, ..p }),
        // With "1+8 chain+vertex", "3 redrawn rough" and "7 wall own unit": the 2³ factorial of
        // the wall's surface, the roughness draw and the wall's unit.
        ("1+3+8", SurfaceReading { roughness_draw: RoughnessDraw::Redraw, ..chain }),
        ("1+7+8", SurfaceReading { wall_own_unit: true, ..chain }),
        ("3+7", SurfaceReading { roughness_draw: RoughnessDraw::Redraw, wall_own_unit: true, ..lit }),
        ("1+3+7+8", SurfaceReading { roughness_draw: RoughnessDraw::Redraw, wall_own_unit: true, ..chain }),
    ]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let samples: u64 = args.next().map(|s| s.parse().expect("samples: an integer")).unwrap_or(6);
    let lattices: u64 = args.next().map(|s| s.parse().expect("lattices: an integer")).unwrap_or(3);
    let tans: Vec<f64> = args
        .next()
        .map(|s| s.split(',').map(|x| x.parse().expect("tan γ list")).collect())
        .unwrap_or_else(|| vec![0.1, 0.2, 0.3, 1.0, 2.0]);
    // Optional: the variants to run (comma-separated names; the literal reading always runs).
    let only: Option<Vec<String>> = args.next().map(|s| s.split(',').map(str::to_string).collect());
    let vars: Vec<_> = variants()
        .into_iter()
        .filter(|(name, _)| *name == "literal" || only.as_ref().is_none_or(|o| o.iter().any(|x| x == name)))
        .collect();
    // (variant, sample, tan) → (e, β, energy error) or the error.
    let mut jobs: Vec<(usize, u64, f64)> = Vec::new();
    for v in 0..vars.len() {
        for s in 0..samples {
            jobs.extend(tans.iter().map(|&t| (v, s, t)));
        }
    }
    let results: Vec<Result<(f64, f64, f64), String>> = jobs
        .par_iter()
        .map(|&(v, s, t)| {
            let seed = 1000 + s;
            let mut scene = oblique_ch4_centred(t.atan(), 0.1, 1600, 1600, 0.03, seed);
            scene.integrator = restitution::integrate::Method::VelocityVerlet;
            scene.dt = 1e-3;
            let mut reading = vars[v].1;
            if reading.fixed_lattice.is_some() {
                reading.fixed_lattice = Some(500 + s % lattices);
            }
            reading.apply(&mut scene, seed);
            let (o, _) = Job::impact(scene).run().map_err(|e| e.to_string())?;
            let get = |k: &str| o.get(k).copied().unwrap_or(f64::NAN);
            Ok((get("e"), get("beta"), get("energy_error")))
        })
        .collect();
    let at = |v: usize, s: u64, t: f64| {
        let i = jobs.iter().position(|&(a, b, c)| (a, b, c) == (v, s, t)).expect("job");
        results[i].as_ref().ok().copied()
    };
    // Per sample: the mean over the angles of a region, for a variant.
    let region = |v: usize, s: u64, far: bool, k: usize| -> Option<f64> {
        let xs: Vec<f64> = tans
            .iter()
            .filter(|&&t| if far { 1.0 / t >= 2.5 - 1e-9 } else { 1.0 / t <= 1.0 + 1e-9 })
            .map(|&t| at(v, s, t).map(|r| [r.0, r.1][k]))
            .collect::<Option<Vec<f64>>>()?;
        (!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)
    };
    println!(
        "{samples} samples × tan γ = {tans:?}; fixed-lattice readings on {lattices} lattices; mean ± se over samples; Δ = variant − literal, paired"
    );
    println!(
        "{:<20} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16} {:>7} {:>9}",
        "variant", "e (cot≥2.5)", "Δe", "β (cot≥2.5)", "Δβ", "β (cot≤1)", "Δβ slide", "failed", "max dE/E"
    );
    for (v, (name, _)) in vars.iter().enumerate() {
        let mut cols = Vec::new();
        for (far, k) in [(true, 0), (true, 1), (false, 1)] {
            let own: Vec<f64> = (0..samples).filter_map(|s| region(v, s, far, k)).collect();
            let diff: Vec<f64> =
                (0..samples).filter_map(|s| Some(region(v, s, far, k)? - region(0, s, far, k)?)).collect();
            let (m, se) = mean_se(&own);
            let (dm, dse) = mean_se(&diff);
            cols.push(format!("{m:>7.3} ± {se:<6.3}"));
            cols.push(if v == 0 { format!("{:>16}", "") } else { format!("{dm:>+7.3} ± {dse:<6.3}") });
        }
        let mine: Vec<&Result<(f64, f64, f64), String>> =
            jobs.iter().zip(&results).filter(|((a, _, _), _)| *a == v).map(|(_, r)| r).collect();
        let failed: Vec<&String> = mine.iter().filter_map(|r| r.as_ref().err()).collect();
        let de = mine.iter().filter_map(|r| r.as_ref().ok().map(|x| x.2)).fold(0.0, f64::max);
        println!("{name:<20} {} {:>7} {de:>9.2e}", cols.join(" "), failed.len());
        for f in failed.iter().take(2) {
            eprintln!("  {name}: {}", f.chars().take(160).collect::<String>());
        }
    }
}
