//! The units probe of Ch. 4: e and β of the Ch. 4 scene (`scene::presets::oblique_ch4_centred`,
//! the scene of Figs 4.5–4.7) at normal speeds other than the dissertation's 0.1c.
//!
//! If our random lattice's material is effectively "slower" than the dissertation's (a units
//! mismatch: Ch. 4.1 quotes E = 9.54 × 10³ m c²/R², we measure E/k = 1.11 in bond units, see
//! fig4_03), its e plateau (0.8 on 2.5 ≤ cot γ ≤ 6) and β plateau (β0 = 0.56) should both be met
//! at one lower v_n. Samples use the pool's seeds (1000 + s), so v_n = 0.1 reproduces the
//! quick ch4 pool.
//!
//! `cargo run --release --example ch4_speed_scan -- [v_n,...] [samples] [tan,...] [dt] [method] [F]`
//! e.g. `-- 0.05,0.07 3 0.1,0.15,0.25,0.4,1,2` (default step: the preset's Forest–Ruth at
//! 10⁻³ R/c; `-- 0.1 12 0.25 2.5e-4 forest_ruth` reruns the pool's samples at a finer step). Prints one row per (v_n, tan γ): mean and
//! standard error of e and β over the samples, and the failed runs with their errors. With
//! `CH4_SCAN_SAMPLES=1` in the environment, each sample's e and β also go to stderr (for paired
//! comparisons of two steps or methods on the same seeds). `F` (default 1) multiplies every spring
//! constant and divides the step by √F (`presets::stiffened`): `-- 0.1 4 0.15,0.4,1 1e-3 fr 24.3`
//! runs Ch. 5's stiff reading (E = 9.54·10³ m c²/R², `shared::ch5::STIFF_FACTOR`) on Ch. 4's scene.

use rayon::prelude::*;
use restitution::harness::Job;
use restitution::scene::presets::oblique_ch4_centred;

fn list(s: Option<String>, default: &[f64]) -> Vec<f64> {
    s.map(|s| s.split(',').map(|x| x.parse().expect("a comma-separated list of numbers")).collect())
        .unwrap_or_else(|| default.to_vec())
}

fn mean_se(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, (var / n).sqrt())
}

fn main() {
    let mut args = std::env::args().skip(1);
    let speeds = list(args.next(), &[0.05, 0.07]);
    let samples: u64 = args.next().map(|s| s.parse().expect("samples: an integer")).unwrap_or(3);
    let tans = list(args.next(), &[0.1, 0.15, 0.25, 0.4, 1.0, 2.0]);
    let dt: Option<f64> = args.next().map(|s| s.parse().expect("dt: a number, R/c"));
    let method =
        args.next().map(|s| restitution::integrate::Method::parse(&s).expect("method: rk4, vv, fr, pefrl or respa<K>"));
    let factor: f64 = args.next().map_or(1.0, |s| s.parse().expect("F: a number"));
    assert!(factor.is_finite() && factor > 0.0, "F must be finite and > 0, got {factor}");
    let jobs: Vec<(f64, f64, u64)> =
        speeds.iter().flat_map(|&v| tans.iter().flat_map(move |&t| (0..samples).map(move |s| (v, t, s)))).collect();
    let out: Vec<_> = jobs
        .par_iter()
        .map(|&(v, t, s)| {
            let mut scene = oblique_ch4_centred(t.atan(), v, 1600, 1600, 0.03, 1000 + s);
            scene.dt = dt.unwrap_or(scene.dt);
            scene.integrator = method.unwrap_or(scene.integrator);
            let scene = if factor == 1.0 { scene } else { restitution::scene::presets::stiffened(scene, factor) };
            Job::impact(scene).run()
        })
        .collect();
    println!("v_n\ttan\tcot\te\tse_e\tbeta\tse_beta\tn_ok");
    for (chunk, jobs) in out.chunks(samples as usize).zip(jobs.chunks(samples as usize)) {
        let (v, t, _) = jobs[0];
        let ok: Vec<_> = chunk.iter().filter_map(|r| r.as_ref().ok()).collect();
        for r in chunk.iter().filter_map(|r| r.as_ref().err()) {
            eprintln!("v_n {v} tan {t}: {r}");
        }
        if std::env::var_os("CH4_SCAN_SAMPLES").is_some() {
            for (s, r) in chunk.iter().enumerate() {
                if let Ok((o, _)) = r {
                    eprintln!(
                        "sample\t{v}\t{t}\t{s}\t{:.6}\t{:.6}",
                        o["e"],
                        o.get("beta").copied().unwrap_or(f64::NAN)
                    );
                }
            }
        }
        let e: Vec<f64> = ok.iter().filter_map(|(o, _)| o.get("e").copied()).collect();
        let b: Vec<f64> = ok.iter().filter_map(|(o, _)| o.get("beta").copied()).collect();
        let ((me, se), (mb, sb)) = (mean_se(&e), mean_se(&b));
        println!("{v}\t{t}\t{:.3}\t{me:.4}\t{se:.4}\t{mb:.4}\t{sb:.4}\t{}", 1.0 / t, ok.len());
    }
}
