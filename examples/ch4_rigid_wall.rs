//! The economy `ch4_rigid_wall`: a rigid potential wall instead of an elastic one, where the wall's
//! compliance would not matter, measured on the Ch. 4 scene (`scene::presets::oblique_ch4_centred`,
//! the scene of Figs 4.5–4.7).
//!
//! Each sample is run twice on the same disk lattice (pool seed 1000 + s): once on Ch. 4.1's
//! elastic random wall (1600 points, k_a = 10, rough surface δ = 0.03 R, Eq 1.15–1.16 contact),
//! once on a rigid potential wall V0 e^{−a0 (y − y_wall)} (Eq 2.1) with the same a0 and V0,
//! acting on the disk's boundary points (the candidates of Eq 1.15), y_wall = 0 (the elastic
//! wall's nominal top). Both with the pool's integrator and step (`shared::ch4`: velocity Verlet
//! at 10⁻³ R/c). Prints, per angle, the mean ± se of e and β on each wall, the paired
//! differences, and the CPU time of each.
//!
//! `cargo run --release --example ch4_rigid_wall -- [samples] [tan,...]`, e.g. `-- 6 0.2,0.5,2`.

use restitution::harness::{Job, Point};
use restitution::integrate::Method;
use restitution::scene::presets::oblique_ch4_centred;
use restitution::scene::spec::{InteractionSpec, SceneSpec, WallPoints};
use std::time::Instant;

/// The Ch. 4 scene with its elastic wall replaced by a rigid potential wall of the same a0, V0.
fn rigid(mut scene: SceneSpec) -> SceneSpec {
    let (a0, v0) = match &scene.interactions[0] {
        InteractionSpec::SurfaceContact { a0, v0, .. } => (*a0, *v0),
        other => panic!("the Ch. 4 preset's first interaction is the surface contact, got {other:?}"),
    };
    scene.bodies.retain(|b| b.name == "disk");
    scene.interactions =
        vec![InteractionSpec::PotentialWall { body: "disk".into(), a0, v0, y_wall: 0.0, points: WallPoints::Boundary }];
    scene
}

fn run(scene: SceneSpec) -> (Option<(f64, f64)>, f64) {
    let t = Instant::now();
    let r = Job::impact(scene).run();
    let cpu = t.elapsed().as_secs_f64();
    match r {
        Ok((o, _)) => (Some((o["e"], o.get("beta").copied().unwrap_or(f64::NAN))), cpu),
        Err(err) => {
            eprintln!("failed: {err}");
            (None, cpu)
        }
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let samples: u64 = args.next().map(|s| s.parse().expect("samples: an integer")).unwrap_or(6);
    let tans: Vec<f64> = args.next().map_or_else(
        || vec![0.2, 0.5, 2.0],
        |s| s.split(',').map(|x| x.parse().expect("tan γ: a comma-separated list of numbers")).collect(),
    );
    println!("tan\tcot\te_elastic\te_rigid\tde\tbeta_elastic\tbeta_rigid\tdbeta\tcpu_elastic_s\tcpu_rigid_s\tn");
    for &t in &tans {
        let (mut ee, mut er, mut be, mut br, mut de, mut db) = (vec![], vec![], vec![], vec![], vec![], vec![]);
        let (mut ce, mut cr) = (0.0, 0.0);
        for s in 0..samples {
            let mut scene = oblique_ch4_centred(t.atan(), 0.1, 1600, 1600, 0.03, 1000 + s);
            scene.integrator = Method::VelocityVerlet;
            scene.dt = 1e-3;
            let (a, ca) = run(scene.clone());
            let (b, cb) = run(rigid(scene));
            ce += ca;
            cr += cb;
            if let (Some(a), Some(b)) = (a, b) {
                ee.push(a.0);
                er.push(b.0);
                be.push(a.1);
                br.push(b.1);
                de.push(b.0 - a.0);
                db.push(b.1 - a.1);
            }
        }
        let f = |v: &[f64]| {
            Point::reduce(t, v).map_or("-".into(), |p| format!("{:.3}±{:.3}", p.mean, p.se.unwrap_or(f64::NAN)))
        };
        println!(
            "{t}\t{:.3}\t{}\t{}\t{}\t{}\t{}\t{}\t{ce:.1}\t{cr:.1}\t{}",
            1.0 / t,
            f(&ee),
            f(&er),
            f(&de),
            f(&be),
            f(&br),
            f(&db),
            de.len()
        );
    }
}
