//! Prints the JSON of `scene::presets::oblique_ch5` (Ch. 5.1's scene) for `restitution scene`.
//!
//! `cargo run --release --example ch5_scene -- <gamma_deg> [speed] [n_disk] [n_wall] [wall_ka_ratio] [roughness] [seed]`

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().expect("numbers")).collect();
    let get = |i: usize, d: f64| a.get(i).copied().unwrap_or(d);
    let spec = restitution::scene::presets::oblique_ch5(
        get(0, 45.0).to_radians(),
        get(1, 0.1),
        get(2, 800.0) as usize,
        get(3, 4000.0) as usize,
        get(4, 0.01),
        get(5, 0.03),
        get(6, 1.0) as u64,
    );
    // The disk's lattice spacing (l_th) and start height, for reading com_y_min as a depth.
    if let Ok(sim) = spec.build() {
        let d = sim.body("disk").expect("named");
        eprintln!("disk spacing (l_th) = {:.5} R, start height = {:.5} R", d.spacing, spec.bodies[0].position[1]);
    }
    println!("{}", serde_json::to_string_pretty(&spec).expect("serialises"));
}
