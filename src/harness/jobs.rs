//! What a run can be, and how each kind reduces to [`Observables`]. The code that turns a
//! job into numbers lives here (under the simulator hash of the cache key), not in the
//! reproductions, so that a cached run is invalidated whenever that code changes.

use super::{Arrays, Observables};
use crate::error::SimError;
use crate::forces::SpringLaw;
use crate::modal::{CompressionRun, ImpactRun, ModalSystem, ModelB, TracePoint};
use crate::scene::{run_impact, ImpactRecord, RunOptions, SceneSpec};
use crate::statics::band::{moduli, BandTest, Protocol};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

/// One run's work.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Job {
    /// An impact of body `impactor` in `scene`, reduced by [`impact_observables`].
    Impact {
        /// The scene.
        scene: Box<SceneSpec>,
        /// The impacting body.
        impactor: String,
        /// Trace recording interval in steps (the contact time is found from every step's
        /// force regardless).
        record_every: u64,
        /// Also record the impactor's initial and final positions (arrays `x_initial`,
        /// `y_initial`, `x_final`, `y_final`, R) and count its changed nearest neighbours
        /// (observables `neighbours_broken`, `neighbours_formed`, [`crate::measure::topology`],
        /// cutoff 1.3 × the lattice spacing): the plastic rearrangement of Fig 2.10.
        #[serde(default)]
        positions: bool,
    },
    /// A normal impact of model B (Ch. 2.1.2) on the potential wall, reduced by
    /// [`modal_impact_observables`].
    ModalImpact {
        /// The model and its numerics.
        model: ModelB,
        /// The impact (speed, temperature and thermal sample, stop rule).
        run: ImpactRun,
        /// Keep at most this many trace points as arrays (`t`, `y0`, `v0`, `h`, `h_disk`,
        /// `f_tot`, `e_internal`; evenly strided over the run); 0 = no arrays.
        #[serde(default)]
        trace_points: usize,
    },
    /// Model B at rest on the wall under a uniform field (Fig 2.4), reduced by
    /// [`modal_compression_observables`].
    ModalCompression {
        /// The model and its numerics.
        model: ModelB,
        /// The field, duration and thermal sample.
        run: CompressionRun,
        /// Keep at most this many trace points as arrays (as for `modal_impact`); 0 = none.
        #[serde(default)]
        trace_points: usize,
    },
    /// A random band stretched to static equilibrium (Ch. 4.1, Fig. 4.3), reduced by
    /// [`band_observables`].
    BandStretch(BandStretch),
}

/// A band of `n` uniform random points ([`crate::lattice::random_band`], lattice seed
/// `seed`), springs ka, kb in bond-length units (k = ka m c²/ℓ², kb m c²/ℓ⁴ with ℓ the
/// band's mean bond length), pulled by total forces F = `loads`[i] · 10⁻⁵ k W (W the
/// width), each solved by Newton; if `damped`, the last load is also relaxed by damped
/// dynamics (η = 0.5 √(k m), velocity Verlet at Δt = 0.05 √(m/k), until the residual
/// force is below 10⁻⁹ F).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BandStretch {
    /// Points.
    pub n: usize,
    /// Length, R.
    pub length: f64,
    /// Width, R.
    pub width: f64,
    /// Lattice seed.
    pub seed: u64,
    /// Linear spring constant, bond-length units.
    pub ka: f64,
    /// Quartic spring constant, bond-length units.
    pub kb: f64,
    /// Loads in units of 10⁻⁵ k W (the dissertation's 200..300 m c²/R keep their numbers).
    pub loads: Vec<f64>,
    /// How the ends are held and the strains measured.
    pub protocol: Protocol,
    /// Whether to relax the last load by damped dynamics too.
    pub damped: bool,
}

impl Job {
    /// An impact of the body named `disk` with a sparse trace.
    pub fn impact(scene: SceneSpec) -> Self {
        Job::Impact { scene: Box::new(scene), impactor: "disk".into(), record_every: 1000, positions: false }
    }

    /// An impact of the body named `disk` that also records its initial and final positions
    /// and counts its changed neighbours (Fig 2.10).
    pub fn impact_with_positions(scene: SceneSpec) -> Self {
        Job::Impact { scene: Box::new(scene), impactor: "disk".into(), record_every: 1000, positions: true }
    }

    /// A model-B impact without trace arrays.
    pub fn modal_impact(model: ModelB, run: ImpactRun) -> Self {
        Job::ModalImpact { model, run, trace_points: 0 }
    }

    /// Runs the job (on the calling thread): its scalar observables and its arrays.
    pub fn run(&self) -> Result<(Observables, Arrays), SimError> {
        match self {
            Job::Impact { scene, impactor, record_every, positions } => {
                scene.validate()?;
                let mut sim = scene.build()?;
                let options =
                    RunOptions { record_every: (*record_every).max(1), snapshot_every: 0, snapshots: *positions };
                let rec = run_impact(&mut sim, impactor, &scene.stop, options)?;
                let mut o = impact_observables(&rec, sim.state.len());
                let mut arrays = Arrays::new();
                if *positions {
                    positions_and_topology(&sim, impactor, &rec, &mut o, &mut arrays)?;
                }
                Ok((o, arrays))
            }
            Job::BandStretch(b) => Ok((band_observables(b)?, Arrays::new())),
            Job::ModalImpact { model, run, trace_points } => {
                let sys = modal_system(model)?;
                let r = sys.impact(run)?;
                Ok((modal_impact_observables(&r, sys.n_modes()), trace_arrays(&r.trace, *trace_points)))
            }
            Job::ModalCompression { model, run, trace_points } => {
                let sys = modal_system(model)?;
                let c = sys.compression(run)?;
                let mut o = Observables::new();
                o.insert("energy_error".into(), c.energy_error);
                o.insert("gap".into(), c.gap);
                let t_half = c.trace.last().map_or(0.0, |p| p.t) / 2.0;
                let (mean, amplitude) = c.oscillation(t_half);
                o.insert("y0_mean_late".into(), mean);
                o.insert("y0_amplitude_late".into(), amplitude);
                o.insert("n_modes".into(), sys.n_modes() as f64);
                Ok((o, trace_arrays(&c.trace, *trace_points)))
            }
        }
    }
}

/// Model B built once per parameter set and process: building selects the modes (root
/// finding, ≈ 0.1–0.2 s at N = 1189), which a thermal ensemble would otherwise repeat for
/// every sample. Keyed by the model's JSON; holds at most a few systems.
fn modal_system(model: &ModelB) -> Result<Arc<ModalSystem>, SimError> {
    static SYSTEMS: OnceLock<Mutex<HashMap<String, Arc<ModalSystem>>>> = OnceLock::new();
    let key = serde_json::to_string(model).expect("models serialise");
    let systems = SYSTEMS.get_or_init(Default::default);
    if let Some(s) = systems.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(Arc::clone(s));
    }
    let sys = Arc::new(ModalSystem::new(model)?);
    let mut map = systems.lock().unwrap_or_else(|e| e.into_inner());
    if map.len() >= 8 {
        map.clear();
    }
    map.insert(key, Arc::clone(&sys));
    Ok(sys)
}

/// The trace as arrays, strided to at most `max_points` entries (the last point always kept).
fn trace_arrays(trace: &[TracePoint], max_points: usize) -> Arrays {
    let mut a = Arrays::new();
    if max_points == 0 || trace.is_empty() {
        return a;
    }
    let stride = trace.len().div_ceil(max_points).max(1);
    let mut picked: Vec<&TracePoint> = trace.iter().step_by(stride).collect();
    if (trace.len() - 1) % stride != 0 {
        picked.push(trace.last().expect("non-empty"));
    }
    let fields: [(&str, fn(&TracePoint) -> f64); 7] = [
        ("t", |p| p.t),
        ("y0", |p| p.y0),
        ("v0", |p| p.v0),
        ("h", |p| p.h),
        ("h_disk", |p| p.h_disk),
        ("f_tot", |p| p.f_tot),
        ("e_internal", |p| p.e_internal),
    ];
    for (name, get) in fields {
        a.insert(name.into(), picked.iter().map(|p| get(p)).collect());
    }
    a
}

/// The scalars of a model-B impact (units R, c, M): `e`, `v_out`, `t_contact`, `max_force`,
/// `max_compression`, `internal_energy_before`, `internal_energy_after`, `energy_error`,
/// `gap`, `t_end`, `steps`, `n_modes`.
pub fn modal_impact_observables(r: &crate::modal::ModalImpact, n_modes: usize) -> Observables {
    let mut o = Observables::new();
    for (k, v) in [
        ("e", r.e),
        ("v_out", r.v_out),
        ("t_contact", r.contact_time),
        ("max_force", r.max_force),
        ("max_compression", r.max_compression),
        ("internal_energy_before", r.internal_energy_before),
        ("internal_energy_after", r.internal_energy_after),
        ("energy_error", r.energy_error),
        ("gap", r.gap),
        ("t_end", r.t_end),
        ("steps", r.steps as f64),
        ("n_modes", n_modes as f64),
    ] {
        if v.is_finite() {
            o.insert(k.into(), v);
        }
    }
    o
}

/// Initial and final positions of the impactor and its changed nearest neighbours.
fn positions_and_topology(
    sim: &crate::scene::Sim,
    impactor: &str,
    rec: &ImpactRecord,
    o: &mut Observables,
    arrays: &mut Arrays,
) -> Result<(), SimError> {
    use crate::error::ParamError;
    let body = sim.body(impactor).ok_or_else(|| ParamError::new("impactor", format!("no body `{impactor}`")))?;
    let range = body.range.clone();
    let (first, last) = match (rec.snapshots.first(), rec.snapshots.last()) {
        (Some(a), Some(b)) => (a, b),
        _ => return Err(ParamError::new("positions", "the run recorded no snapshots").into()),
    };
    arrays.insert("x_initial".into(), first.x[range.clone()].to_vec());
    arrays.insert("y_initial".into(), first.y[range.clone()].to_vec());
    arrays.insert("x_final".into(), last.x[range.clone()].to_vec());
    arrays.insert("y_final".into(), last.y[range.clone()].to_vec());
    let springs = &sim.model.springs;
    let bonds: Vec<(u32, u32)> = (0..springs.len())
        .map(|b| springs.ends(b))
        .filter(|(i, j)| range.contains(i) && range.contains(j))
        .map(|(i, j)| (i as u32, j as u32))
        .collect();
    let change = crate::measure::topology::count_changed_neighbours(&bonds, &last.x, &last.y, 1.3 * body.spacing)?;
    o.insert("neighbours_broken".into(), change.broken as f64);
    o.insert("neighbours_formed".into(), change.formed as f64);
    Ok(())
}

/// Runs a [`BandStretch`]. Observables: `young`, `poisson` (from all loads,
/// [`moduli`]), `young_over_k`; per load i `young_i`, `poisson_i`, `newton_iterations_i`;
/// `k` (m c²/R²), `ell`, `width_measured` (R), `points`, `bonds`; `newton_s` (wall time of
/// all Newton solves). With `damped`: `young_damped`, `poisson_damped` (last load),
/// `young_newton_last`, `poisson_newton_last`, `damped_steps`, `damped_s` and
/// `newton_last_s` (fastest of three Newton solves of the same load), wall times in s.
pub fn band_observables(b: &BandStretch) -> Result<Observables, SimError> {
    use crate::error::ParamError;
    if b.loads.is_empty() {
        return Err(ParamError::new("loads", "needs at least one load").into());
    }
    let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(b.seed);
    let lattice = crate::lattice::random_band(b.n, b.length, b.width, &mut rng)
        .map_err(|e| SimError::from(ParamError::new("lattice", e.to_string())))?;
    let ell = lattice.spacing;
    let law = SpringLaw { ka: b.ka / (ell * ell), kb: b.kb / ell.powi(4), eta: 0.0 };
    let bonds = lattice.bonds.len();
    let band = BandTest::with_protocol(lattice, law, b.protocol)?;
    let statics = |e: crate::statics::StaticsError| SimError::from(ParamError::new("statics", e.to_string()));
    let force = |load: f64| load * 1e-5 * law.ka * band.width();
    let mut o = Observables::new();
    let t = Instant::now();
    let mut loaded = vec![];
    for (i, &load) in b.loads.iter().enumerate() {
        let (l, _) = band.solve_static(force(load)).map_err(statics)?;
        o.insert(format!("young_{i}"), l.young);
        o.insert(format!("poisson_{i}"), l.poisson);
        o.insert(format!("newton_iterations_{i}"), l.iterations as f64);
        loaded.push(l);
    }
    o.insert("newton_s".into(), t.elapsed().as_secs_f64());
    let (young, poisson) = moduli(band.width(), &loaded);
    o.insert("young".into(), young);
    o.insert("poisson".into(), poisson);
    o.insert("young_over_k".into(), young / law.ka);
    o.insert("k".into(), law.ka);
    o.insert("ell".into(), ell);
    o.insert("width_measured".into(), band.width());
    o.insert("points".into(), band.len() as f64);
    o.insert("bonds".into(), bonds as f64);
    if b.damped {
        let f = force(*b.loads.last().expect("checked non-empty"));
        let mut newton_s = f64::INFINITY;
        for _ in 0..3 {
            let t = Instant::now();
            band.solve_static(f).map_err(statics)?;
            newton_s = newton_s.min(t.elapsed().as_secs_f64());
        }
        let t = Instant::now();
        let d = band.relax(f, 0.5 * law.ka.sqrt(), 1.0, 0.05 / law.ka.sqrt(), 1e-9 * f, 1e6)?;
        o.insert("damped_s".into(), t.elapsed().as_secs_f64());
        o.insert("newton_last_s".into(), newton_s);
        let last = loaded.last().expect("checked non-empty");
        o.insert("young_damped".into(), d.young);
        o.insert("poisson_damped".into(), d.poisson);
        o.insert("young_newton_last".into(), last.young);
        o.insert("poisson_newton_last".into(), last.poisson);
        o.insert("damped_steps".into(), d.iterations as f64);
    }
    Ok(o)
}

/// The scalars of an impact: `e`, `beta`, `mu` (where defined); `t_contact`, `t_start`,
/// `t_end` (R/c) and `peak_force` (m c²/R) from the force series; `t_separation`;
/// `energy_error` (largest relative error); `internal_energy_after` (m c²); `steps`;
/// `points`; `v_n_before`, `v_n_after` (c); the centre-of-mass velocities `vx_before`,
/// `vy_before`, `vx_after`, `vy_after` (c), `omega_before`, `omega_after` (rad per R/c),
/// the wall's impulse `impulse_x`, `impulse_y` (m c); at the recorded sample of largest
/// normal force `t_peak` (R/c), `com_x_peak`, `com_y_peak` (R); and the lowest recorded
/// centre height `com_y_min` (R). Recorded samples are every `RunOptions::record_every` steps.
pub fn impact_observables(rec: &ImpactRecord, points: usize) -> Observables {
    let mut o = Observables::new();
    let mut put = |k: &str, v: Option<f64>| {
        if let Some(v) = v.filter(|v| v.is_finite()) {
            o.insert(k.into(), v);
        }
    };
    put("e", rec.e);
    put("beta", rec.beta);
    put("mu", rec.mu);
    if let Some(t) = rec.timing {
        put("t_contact", Some(t.duration()));
        put("t_start", Some(t.start));
        put("t_end", Some(t.end));
        put("peak_force", Some(t.peak));
    }
    put("t_separation", Some(rec.t_separation));
    put("energy_error", Some(rec.max_energy_error));
    put("internal_energy_after", Some(rec.internal_energy_after));
    put("steps", Some(rec.steps as f64));
    put("points", Some(points as f64));
    put("v_n_before", rec.collision.v_n_before());
    put("v_n_after", rec.collision.v_n_after());
    let c = &rec.collision;
    for (k, v) in [
        ("vx_before", c.v_before[0]),
        ("vy_before", c.v_before[1]),
        ("vx_after", c.v_after[0]),
        ("vy_after", c.v_after[1]),
        ("omega_before", c.omega_before),
        ("omega_after", c.omega_after),
        ("impulse_x", rec.impulse[0]),
        ("impulse_y", rec.impulse[1]),
    ] {
        put(k, Some(v));
    }
    // The recorded sample of largest normal force: where and when the contact is hardest.
    let tr = &rec.trace;
    if let Some(i) = (0..tr.force.len().min(tr.com.len()).min(tr.t.len()))
        .max_by(|&a, &b| tr.force[a][1].abs().total_cmp(&tr.force[b][1].abs()))
    {
        put("t_peak", Some(tr.t[i]));
        put("com_x_peak", Some(tr.com[i][0]));
        put("com_y_peak", Some(tr.com[i][1]));
    }
    put("com_y_min", tr.com.iter().map(|c| c[1]).min_by(f64::total_cmp));
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_stretch_jobs_round_trip_and_run_deterministically() {
        let job = Job::BandStretch(BandStretch {
            n: 120,
            length: 1.2,
            width: 0.3,
            seed: 4,
            ka: 1.0,
            kb: 1e-3,
            loads: vec![200.0, 300.0],
            protocol: Protocol::default(),
            damped: false,
        });
        let text = serde_json::to_string(&job).unwrap();
        assert!(text.contains("\"kind\":\"band_stretch\""), "{text}");
        assert_eq!(serde_json::from_str::<Job>(&text).unwrap(), job);
        let ((a, _), (b, _)) = (job.run().unwrap(), job.run().unwrap());
        assert_eq!(a.get("young"), b.get("young"));
        assert!(a["poisson"] > 0.0 && a["young_over_k"] > 0.5, "{a:?}");
    }

    #[test]
    fn modal_impact_jobs_give_e_and_strided_traces() {
        let mut model = ModelB::with_modes(6, 24);
        model.n_points = model.default_points();
        let job = Job::ModalImpact { model, run: ImpactRun::at(0.1), trace_points: 50 };
        let text = serde_json::to_string(&job).unwrap();
        assert!(text.contains("\"kind\":\"modal_impact\""), "{text}");
        assert_eq!(serde_json::from_str::<Job>(&text).unwrap(), job);
        let (o, a) = job.run().unwrap();
        assert!(o["e"] > 0.5 && o["e"] <= 1.0 + 1e-9, "{o:?}");
        let n = a["t"].len();
        assert!((2..=51).contains(&n), "{n}");
        assert!(a["t"].windows(2).all(|w| w[1] > w[0]));
        assert_eq!(a["f_tot"].len(), n);
    }

    #[test]
    fn impacts_with_positions_count_no_changes_in_a_gentle_impact() {
        let scene = crate::scene::presets::model_a(0.05, 0.0, 500.0, 6.0, crate::integrate::Method::ForestRuth, 0.02);
        let (o, a) = Job::impact_with_positions(scene).run().unwrap();
        assert_eq!(o["neighbours_broken"], 0.0, "{o:?}");
        assert_eq!(o["neighbours_formed"], 0.0, "{o:?}");
        assert_eq!(a["x_final"].len(), o["points"] as usize);
        assert_eq!(a["x_initial"].len(), a["y_final"].len());
    }
}
