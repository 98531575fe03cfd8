//! The options that make Ch. 4–5's unstated choices reachable from the scene JSON
//! (`reproductions/shared/ch4.rs`, "Readings of the text"): their defaults are today's
//! behaviour and are left out of the JSON (so every cached run keeps its key), and each
//! literal reading does what its doc says.

use restitution::forces::{SpringEnds, SurfaceContact};
use restitution::lattice::{self, RectSurface, Roughness, RoughnessDraw};
use restitution::scene::spec::build_lattice;
use restitution::scene::{presets, InteractionSpec, LatticeSpec};

fn rng(seed: u64) -> rand::rngs::StdRng {
    use rand::SeedableRng;
    rand::rngs::StdRng::seed_from_u64(seed)
}

#[test]
fn defaults_are_left_out_of_the_json() {
    let text = serde_json::to_string(&presets::oblique_ch4(0.5, 0.1, 200, 200, 0.03, 1)).unwrap();
    for key in ["roughness_draw", "roughness_seed", "\"surface\"", "\"ends\""] {
        assert!(!text.contains(key), "{key} in {text}");
    }
}

/// Rms displacement of the surface points of a rough random disk from the same disk built
/// smooth from the same stream (the points are drawn before the roughness).
fn rms_roughness(draw: RoughnessDraw, seed: u64) -> f64 {
    let opts = lattice::DiskOptions::default();
    let smooth =
        lattice::random_disk_with(1600, 1.0, lattice::Sampling::Uniform, Roughness::NONE, &opts, &mut rng(seed))
            .unwrap();
    let rough = Roughness::isotropic(0.03).with_draw(draw);
    let l = lattice::random_disk_with(1600, 1.0, lattice::Sampling::Uniform, rough, &opts, &mut rng(seed)).unwrap();
    let d2: Vec<f64> = l
        .boundary
        .iter()
        .map(|&v| {
            let (a, b) = (l.points[v as usize], smooth.points[v as usize]);
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)) / 2.0
        })
        .collect();
    (d2.iter().sum::<f64>() / d2.len() as f64).sqrt()
}

#[test]
fn plain_roughness_is_the_untruncated_gaussian() {
    // Per coordinate, over 10 disks of ≈ 142 surface points: plain draws give δ = 0.03 to
    // within sampling noise (≈ 2 % at 1420 points × 2 coordinates); redraws truncate it.
    let (plain, redraw): (Vec<f64>, Vec<f64>) =
        (1..=10).map(|s| (rms_roughness(RoughnessDraw::Plain, s), rms_roughness(RoughnessDraw::Redraw, s))).unzip();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (p, r) = (mean(&plain), mean(&redraw));
    eprintln!("rms displacement per coordinate: plain {p:.4} R, redraw {r:.4} R (δ = 0.03 R)");
    assert!((p - 0.03).abs() < 0.0015, "plain {p}");
    assert!(r < p - 0.002, "redraw {r} against plain {p}");
}

#[test]
fn roughness_seed_keeps_the_lattice_and_redraws_the_roughness() {
    let spec = |roughness_seed| LatticeSpec::RandomDisk {
        n: 800,
        radius: 1.0,
        sampling: Default::default(),
        roughness: 0.03,
        roughness_mode: Default::default(),
        roughness_draw: Default::default(),
        roughness_seed,
        options: Default::default(),
    };
    let a = build_lattice(&spec(Some(1)), &mut rng(7)).unwrap();
    let b = build_lattice(&spec(Some(2)), &mut rng(7)).unwrap();
    let c = build_lattice(&spec(Some(1)), &mut rng(7)).unwrap();
    assert_eq!(a.points, c.points, "deterministic");
    assert_eq!(a.bonds.len(), b.bonds.len());
    let surface: std::collections::BTreeSet<u32> = a.boundary.iter().copied().collect();
    let (mut same, mut moved) = (0, 0);
    for (k, (p, q)) in a.points.iter().zip(&b.points).enumerate() {
        if surface.contains(&(k as u32)) {
            moved += usize::from(p != q);
        } else {
            assert_eq!(p, q, "interior point {k} moved");
            same += 1;
        }
    }
    assert!(same > 600 && moved == surface.len(), "{same} interior, {moved} of {} surface moved", surface.len());
}

#[test]
fn hull_wall_is_random_points_with_the_hull_as_its_surface() {
    let l = lattice::random_rect_hull(1600, 8.0, 2.0, Roughness::NONE, &mut rng(3)).unwrap();
    assert_eq!(l.points.len(), 1600);
    assert!(l.points.iter().all(|p| p[0].abs() <= 4.0 && (-2.0..=0.0).contains(&p[1])));
    let xs: Vec<f64> = l.top.iter().map(|&v| l.points[v as usize][0]).collect();
    assert!(xs.windows(2).all(|w| w[0] < w[1]), "top runs left to right");
    for w in l.top.windows(2) {
        let (i, j) = (w[0].min(w[1]), w[0].max(w[1]));
        assert!(l.bonds.iter().any(|b| (b.i, b.j) == (i, j)), "top chain is bonded");
    }
    // The hull of random points has long facets; the populated chain has the mean spacing.
    let chain = lattice::random_rect(1600, 8.0, 2.0, Roughness::NONE, &mut rng(3)).unwrap();
    eprintln!("top chain: {} hull points against {} populated", l.top.len(), chain.top.len());
    assert!(l.top.len() < chain.top.len() / 2);
    // A strip one mean spacing (0.1 R) wide: ≈ 20 points at each 2R end, ≈ 80 along the 8R bottom.
    for (side, expect) in [(&l.left, 20), (&l.right, 20), (&l.bottom, 80)] {
        assert!(
            side.len() * 2 > expect && side.len() < 2 * expect,
            "{} points on a side, ≈ {expect} expected",
            side.len()
        );
    }
}

#[test]
fn literal_scene_builds_and_steps() {
    let mut spec = presets::oblique_ch4(0.5, 0.1, 400, 400, 0.03, 2);
    if let LatticeSpec::RandomRect { surface, roughness_draw, .. } = &mut spec.bodies[1].lattice {
        *surface = RectSurface::Hull;
        *roughness_draw = RoughnessDraw::Plain;
    }
    if let LatticeSpec::RandomDisk { roughness_draw, roughness_seed, options, sampling, .. } =
        &mut spec.bodies[0].lattice
    {
        *roughness_draw = RoughnessDraw::Plain;
        *roughness_seed = Some(11);
        *options = lattice::DiskOptions::LITERAL;
        *sampling = lattice::Sampling::Polar;
    }
    if let InteractionSpec::SurfaceContact { ends, .. } = &mut spec.interactions[0] {
        *ends = SpringEnds::Normal;
    }
    let text = serde_json::to_string(&spec).unwrap();
    assert!(text.contains("\"surface\":\"hull\"") && text.contains("\"ends\":\"normal\""), "{text}");
    let back = restitution::scene::SceneSpec::from_json(&text).unwrap();
    assert_eq!(back, spec);
    let mut sim = back.build().unwrap();
    for _ in 0..200 {
        sim.advance().unwrap();
    }
}

#[test]
fn spring_ends_normal_pushes_along_the_spring_normal() {
    // One wall spring from (0, 0) to (1, 0); a disk point just beyond its right end.
    let q = [0.0, 0.0, 1.0, 0.0, 1.01, 0.01];
    let force = |ends| {
        let mut c = SurfaceContact::new(vec![2], vec![0, 1], 300.0, 150.0, 0.05).unwrap().with_ends(ends);
        let mut f = vec![0.0; 6];
        c.add_forces(&q, &mut f).unwrap().force_on_disk
    };
    let (v, n) = (force(SpringEnds::Vertex), force(SpringEnds::Normal));
    // Central from the vertex: along (0.01, 0.01); along the normal: straight up.
    assert!((v[0] - v[1]).abs() < 1e-9 * v[1] && v[0] > 0.0, "{v:?}");
    assert!(n[0] == 0.0 && n[1] > 0.0, "{n:?}");
    assert!((n[1] - v[0].hypot(v[1])).abs() < 1e-9 * n[1], "same magnitude: {n:?} {v:?}");
}

/// Ch. 5's literal reading reaches its scene before the start height is measured: the scene
/// builds, starts clear of the wall, and its lattices are the reading's (hull wall, no ring); with
/// no reading the preset is the one every committed Ch. 5 run used.
#[test]
fn ch5_literal_reading_measures_its_own_start_height() {
    let lit = presets::SurfaceReading::literal_ch5();
    let base = presets::oblique_ch5(1.0f64.atan(), 0.1, 200, 1000, 0.01, 0.03, 7);
    assert_eq!(presets::oblique_ch5_read(1.0f64.atan(), 0.1, 200, 1000, 0.01, 0.03, 7, None), base);
    let spec = presets::oblique_ch5_read(1.0f64.atan(), 0.1, 200, 1000, 0.01, 0.03, 7, Some(&lit));
    let LatticeSpec::RandomRect { surface, .. } = &spec.bodies[1].lattice else { panic!("wall") };
    assert_eq!(*surface, RectSurface::Hull);
    assert!(spec.bodies[0].position[1] != base.bodies[0].position[1], "the lift is the literal lattices'");
    let sim = spec.build().expect("builds");
    let p = sim.state.split();
    let (disk, wall) = (sim.body("disk").unwrap(), sim.body("wall").unwrap());
    let low = disk.range.clone().map(|i| p.y[i]).fold(f64::INFINITY, f64::min);
    let high = wall.top.iter().map(|&i| p.y[i as usize]).fold(f64::NEG_INFINITY, f64::max);
    // The preset's margin: the disk's mean spacing + 0.005 R above the wall's highest top point.
    assert!(low - high > 0.005 && low - high < 0.3, "gap {}", low - high);
}
