//! How a disk point gets through the soft wall in Ch. 5's scene (fig5_02's failure).
//!
//! Steps `presets::oblique_ch5` by hand with velocity Verlet and, when the run stops with
//! `Fault::Penetration`, prints the geometry around the failing point: the wall chain near
//! it (stretch of each surface spring and the turning angle at each vertex), how many wall
//! points lie inside the disk's boundary polygon, how many wall and disk triangles are folded,
//! and the recent history of the failing point's signed distance to the spring it crossed.
//!
//! `cargo run --release --example ch5_penetration -- [psi1] [speed] [wall_ka_ratio] [roughness] [seed] [n_disk] [n_wall] [dt] [facing]`
//! (defaults 3, 0.1, 0.01, 0.03, 1000, 800, 4000, 1e-3, 0). `facing` = 1 runs the contact with
//! `FoldRule::Facing` instead of Eq 1.15's literal nearest-spring rule.

use restitution::error::Fault;
use restitution::forces::FoldRule;
use restitution::integrate::{deinterleave, Method};
use restitution::measure::inverted_triangles;
use restitution::scene::presets;
use std::collections::VecDeque;

/// Signed distance of p from the line a→b, positive on the left (outside for a chain running +x).
fn signed(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = (dx * dx + dy * dy).sqrt();
    ((p[1] - a[1]) * dx - (p[0] - a[0]) * dy) / l
}

/// Whether p lies inside the closed polygon (even–odd rule).
fn inside(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
            c = !c;
        }
    }
    c
}

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| {
        a.get(i).map_or(d, |s| s.parse().unwrap_or_else(|_| panic!("argument {i}: `{s}` is not a number")))
    };
    let (psi1, speed, ratio, delta, seed) =
        (num(0, 3.0), num(1, 0.1), num(2, 0.01), num(3, 0.03), num(4, 1000.0) as u64);
    let (nd, nw, dt) = (num(5, 800.0) as usize, num(6, 4000.0) as usize, num(7, 1e-3));
    let mut spec = presets::oblique_ch5(psi1.atan(), speed, nd, nw, ratio, delta, seed);
    spec.integrator = Method::VelocityVerlet;
    spec.dt = dt;
    if num(8, 0.0) != 0.0 {
        spec = presets::with_folds(spec, FoldRule::Facing);
    }
    let t_max = spec.stop.t_max;
    let mut sim = spec.build().unwrap_or_else(|e| panic!("scene: {e}"));
    let disk = sim.body("disk").expect("disk").clone();
    let wall = sim.body("wall").expect("wall").clone();
    println!(
        "psi1 {psi1} speed {speed} wall/disk ka {ratio} delta {delta} seed {seed}: disk {} points (spacing {:.4} R), wall {} points (spacing {:.4} R), top chain {}",
        disk.len(),
        disk.spacing,
        wall.len(),
        wall.spacing,
        wall.top.len()
    );
    let rest: Vec<f64> = {
        let s = &sim.state;
        wall.top.windows(2).map(|w| dist(s.pos(w[0] as usize), s.pos(w[1] as usize))).collect()
    };
    let mut history: VecDeque<(f64, Vec<f64>)> = VecDeque::new();
    let steps = (t_max / dt).ceil() as u64;
    let mut census_next = 0.0;
    for _ in 0..steps {
        match sim.advance() {
            Ok(()) => {}
            Err(e) => {
                println!("stopped: {e}");
                if let Fault::Penetration { point, a, b } = e.fault {
                    report(&sim, &disk, &wall, &rest, point, a, b, &history);
                }
                return;
            }
        }
        // Keep the last 40 states of the disk boundary and wall chain (every step).
        let s = &sim.state;
        let mut snap = Vec::with_capacity(2 * (disk.boundary.len() + wall.top.len()));
        for &i in disk.boundary.iter().chain(&wall.top) {
            snap.extend(s.pos(i as usize));
        }
        history.push_back((s.t, snap));
        if history.len() > 40 {
            history.pop_front();
        }
        if s.t >= census_next {
            census_next += 5.0;
            let (x, y) = deinterleave(&s.q);
            let poly: Vec<[f64; 2]> = disk.boundary.iter().map(|&i| s.pos(i as usize)).collect();
            let wall_in_disk = wall.top.iter().filter(|&&i| inside(s.pos(i as usize), &poly)).count();
            println!(
                "t {:7.2}: wall top points inside the disk {wall_in_disk}, folded wall triangles {}, folded disk triangles {}",
                s.t,
                inverted_triangles(&wall.triangles, &x, &y).len(),
                inverted_triangles(&disk.triangles, &x, &y).len()
            );
        }
    }
    println!("completed at t = {:.2}", sim.state.t);
}

fn dist(p: [f64; 2], q: [f64; 2]) -> f64 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt()
}

#[allow(clippy::too_many_arguments)]
fn report(
    sim: &restitution::scene::Sim,
    disk: &restitution::scene::Body,
    wall: &restitution::scene::Body,
    rest: &[f64],
    point: usize,
    a: usize,
    b: usize,
    history: &VecDeque<(f64, Vec<f64>)>,
) {
    let s = &sim.state;
    let (x, y) = deinterleave(&s.q);
    let poly: Vec<[f64; 2]> = disk.boundary.iter().map(|&i| s.pos(i as usize)).collect();
    let wall_in_disk: Vec<u32> = wall.top.iter().copied().filter(|&i| inside(s.pos(i as usize), &poly)).collect();
    println!(
        "point {point} at ({:.5}, {:.5}) v ({:.4}, {:.4}); spring ({a}, {b}); wall top points inside the disk polygon: {} {:?}",
        s.x(point),
        s.y(point),
        s.vel(point)[0],
        s.vel(point)[1],
        wall_in_disk.len(),
        &wall_in_disk[..wall_in_disk.len().min(12)]
    );
    println!(
        "folded wall triangles {}, folded disk triangles {}",
        inverted_triangles(&wall.triangles, &x, &y).len(),
        inverted_triangles(&disk.triangles, &x, &y).len()
    );
    let k = wall.top.iter().position(|&i| i as usize == a).expect("a on the chain");
    println!("wall chain around the spring (k, index, x, y, stretch of spring k→k+1, turn angle at k in degrees, signed distance of the point to spring k→k+1):");
    for j in k.saturating_sub(4)..(k + 6).min(wall.top.len() - 1) {
        let (pj, pn) = (s.pos(wall.top[j] as usize), s.pos(wall.top[j + 1] as usize));
        let turn = if j > 0 {
            let pp = s.pos(wall.top[j - 1] as usize);
            let (u, w) = ([pj[0] - pp[0], pj[1] - pp[1]], [pn[0] - pj[0], pn[1] - pj[1]]);
            (u[0] * w[1] - u[1] * w[0]).atan2(u[0] * w[0] + u[1] * w[1]).to_degrees()
        } else {
            f64::NAN
        };
        println!(
            "  {j:4} {:5} ({:8.5}, {:8.5}) stretch {:+.3} turn {:+7.2} d {:+.5}",
            wall.top[j],
            pj[0],
            pj[1],
            dist(pj, pn) / rest[j] - 1.0,
            turn,
            signed(s.pos(point), pj, pn)
        );
    }
    // The failing point's neighbours on the disk boundary.
    let bi = disk.boundary.iter().position(|&i| i as usize == point);
    if let Some(bi) = bi {
        let n = disk.boundary.len();
        print!("disk boundary around the point (x, y):");
        for d in [n - 2, n - 1, 0, 1, 2] {
            let q = s.pos(disk.boundary[(bi + d) % n] as usize);
            print!(" ({:.5}, {:.5})", q[0], q[1]);
        }
        println!();
    } else {
        println!("the point is not on the disk boundary");
    }
    // History of the signed distance to spring (a, b).
    let nb = disk.boundary.len();
    let (pi, ka) = (bi.unwrap_or(0), k);
    println!("history (t, signed distance of the point to spring ({a}, {b}), R):");
    for (t, snap) in history.iter().step_by(4) {
        let p = [snap[2 * pi], snap[2 * pi + 1]];
        let w0 = [snap[2 * (nb + ka)], snap[2 * (nb + ka) + 1]];
        let w1 = [snap[2 * (nb + ka + 1)], snap[2 * (nb + ka + 1) + 1]];
        println!("  {t:.4} {:+.6}", signed(p, w0, w1));
    }
}
