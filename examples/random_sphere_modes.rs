//! The random sphere's lowest modes beside Lamb's, with the shell on or off, and the moduli
//! of three random bars at the sphere's point density (the measurement behind
//! `restitution lattice-modes --lattice random_sphere`, with the shell made a choice):
//! `cargo run --release --example random_sphere_modes -- N N_BAR SHELL [SLIVER]` (SHELL 1 or 0;
//! SLIVER a cell quality q: bond the slivers of quality below q/100 in the bars and the ball,
//! `lattice::bond_slivers`; 0 or absent: none), e.g. `-- 1500 6000 1 10`. Dense eigensolve:
//! N ≤ 4000.

use rand::SeedableRng;
fn main() {
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    if !(3..=4).contains(&args.len())
        || args[0] < 50
        || args[1] < 50
        || args[2] > 1
        || args.get(3).is_some_and(|&q| q > 100)
    {
        eprintln!("usage: random_sphere_modes N N_BAR SHELL [SLIVER]   (N, N_BAR >= 50; SHELL 0 or 1; SLIVER 0..=100, in hundredths of the cell quality), e.g. 1500 6000 1 10");
        std::process::exit(2);
    }
    let sliver = args.get(3).copied().unwrap_or(0);
    let treat = |l: &mut restitution::lattice::Lattice<3>| {
        (sliver > 0).then(|| restitution::lattice::bond_slivers(l, sliver as f64 / 100.0).unwrap())
    };
    let (n, nbar) = (args[0], args[1]);
    let vpp = 4.0 / 3.0 * std::f64::consts::PI / n as f64; // volume per point, R = 1
    let w = (nbar as f64 * vpp / 3.0).cbrt();
    let (mut es, mut nus) = (vec![], vec![]);
    for seed in 0..3u64 {
        let mut rng = rand::rngs::StdRng::seed_from_u64(100 + seed);
        let mut l = restitution::lattice::random_bar3(nbar, w, w, 3.0 * w, &mut rng).unwrap();
        let c = restitution::lattice::SliverCensus::of(&l);
        println!("bar {seed}: slivers in {} out {} of {} cells", c.interior_below_0_1, c.boundary_below_0_1, c.cells);
        if let Some(b) = treat(&mut l) {
            println!("bar {seed}: {} slivers, {} bonds added to {}", b.slivers, b.added, l.bonds.len() - b.added);
        }
        let m = restitution::statics::bar::stretched_bar(&l, 1.0, w * w, 2, &l.bottom, &l.top).unwrap();
        es.push(m.e);
        nus.push(m.nu);
    }
    let e = es.iter().sum::<f64>() / 3.0;
    let nu = nus.iter().sum::<f64>() / 3.0;
    let rho = 1.0 / vpp;
    let cs = (e / (2.0 * (1.0 + nu)) / rho).sqrt();
    println!("bar: E {e:.4} ({es:?}) nu {nu:.4} ({nus:?}) c_s {cs:.5}");
    let mut rng = rand::rngs::StdRng::seed_from_u64(1);
    let opts = restitution::lattice::BallOptions { shell: args[2] == 1, drop_caps: true };
    let mut ball = restitution::lattice::random_ball(n, 1.0, &opts, &mut rng).unwrap();
    let c = restitution::lattice::SliverCensus::of(&ball);
    if let Some(b) = treat(&mut ball) {
        println!("ball: {} slivers bonded with {} extra bonds", b.slivers, b.added);
    }
    println!(
        "ball: {} points {} bonds, slivers in {} out {} of {} (min {:.4})",
        ball.points.len(),
        ball.bonds.len(),
        c.interior_below_0_1,
        c.boundary_below_0_1,
        c.cells,
        c.interior_min
    );
    let t = std::time::Instant::now();
    let fm = restitution::statics::modes::free_modes(&ball, 1.0, 1.0, 30).unwrap();
    println!("modes in {:.1} s, zero {}", t.elapsed().as_secs_f64(), fm.zero_modes);
    let lamb = restitution::theory::lamb::spectrum(nu, 7.0, 10).unwrap();
    let mut flat = vec![];
    for m in &lamb {
        for _ in 0..m.multiplicity {
            flat.push((m.omega_r_over_cs, format!("{:?}{}n{}", m.kind, m.l, m.n)));
        }
    }
    for (k, w) in fm.omega.iter().enumerate() {
        let x = w / cs;
        println!(
            "{:>3} {:.4}  lamb {:.4} {}  rel {:+.3}  ω {:.5}",
            k + 1,
            x,
            flat[k].0,
            flat[k].1,
            x / flat[k].0 - 1.0,
            w
        );
    }
}
