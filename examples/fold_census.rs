//! How many triangles of the disk turn over (fold) during a Ch. 4 oblique impact, and where.
//!
//! The scenes of Figs 4.5–4.7 run with the inversion check off (`Checks::inversion_every` = 0),
//! as the dissertation's spring model has no area term: a triangle whose corner passes through
//! its opposite edge costs only the springs' length changes. This census steps the scene by
//! hand and counts, every 10 steps, the disk's triangles with non-positive signed area; for each
//! triangle that ever folds it records its centroid's distance from the disk's centre (in units
//! of the disk radius: ≈ 1 is the surface) and whether it is folded at the end.
//!
//! `cargo run --release --example fold_census -- [gamma_deg] [points] [roughness] [seeds] [t_max]`
//! (defaults 30, 1600, 0.03, 3, 12).

use restitution::integrate::{deinterleave, Method};
use restitution::measure::inverted_triangles;
use restitution::scene::presets;
use std::collections::BTreeMap;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| {
        a.get(i).map_or(d, |s| s.parse().unwrap_or_else(|_| panic!("argument {i}: `{s}` is not a number")))
    };
    let (gamma, points, delta, seeds, t_max) =
        (num(0, 30.0), num(1, 1600.0) as usize, num(2, 0.03), num(3, 3.0) as u64, num(4, 12.0));
    println!(
        "seed\tfolded_ever\tmax_at_once\tfolded_at_end\tfirst_fold_t\tcentroid_r_min\tcentroid_r_median\ttriangles"
    );
    for seed in 1..=seeds {
        let mut spec = presets::oblique_ch4_centred(gamma.to_radians(), 0.1, points, points, delta, seed);
        spec.integrator = Method::VelocityVerlet;
        spec.dt = 1e-3;
        let mut sim = spec.build().unwrap_or_else(|e| panic!("scene: {e}"));
        let disk = sim.body("disk").expect("disk").clone();
        let mut ever: BTreeMap<usize, f64> = BTreeMap::new();
        let (mut max_at_once, mut first) = (0, f64::NAN);
        let steps = (t_max / sim.dt).ceil() as u64;
        for k in 0..steps {
            if let Err(e) = sim.advance() {
                println!("{seed}\tblew up: {e}");
                break;
            }
            if k % 10 != 0 {
                continue;
            }
            let s = &sim.state;
            let n = disk.range.len() as f64;
            let (cx, cy) = disk.range.clone().fold((0.0, 0.0), |(x, y), i| (x + s.x(i) / n, y + s.y(i) / n));
            let (x, y) = deinterleave(&s.q);
            let folded = inverted_triangles(&disk.triangles, &x, &y);
            if !folded.is_empty() && first.is_nan() {
                first = s.t;
            }
            for &ti in &folded {
                ever.entry(ti).or_insert_with(|| {
                    let t = disk.triangles[ti];
                    let (px, py) =
                        t.iter().fold((0.0, 0.0), |(a, b), &p| (a + x[p as usize] / 3.0, b + y[p as usize] / 3.0));
                    ((px - cx).powi(2) + (py - cy).powi(2)).sqrt() / disk.radius.max(1e-12)
                });
            }
            let now = folded.len();
            max_at_once = max_at_once.max(now);
        }
        let (x, y) = deinterleave(&sim.state.q);
        let at_end = inverted_triangles(&disk.triangles, &x, &y).len();
        let mut r: Vec<f64> = ever.values().copied().collect();
        r.sort_by(f64::total_cmp);
        let (rmin, rmed) = (r.first().copied().unwrap_or(f64::NAN), r.get(r.len() / 2).copied().unwrap_or(f64::NAN));
        println!(
            "{seed}\t{}\t{max_at_once}\t{at_end}\t{first:.3}\t{rmin:.3}\t{rmed:.3}\t{}",
            ever.len(),
            disk.triangles.len()
        );
    }
}
