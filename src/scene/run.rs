//! Running an impact: step until the impactor has touched the wall and left it, then
//! reduce to e, β, μ, the contact timing and the energies.

use super::sim::Sim;
use super::spec::StopRule;
use crate::error::{Fault, ParamError, SimError};
use crate::measure::{self, BodyKinematics, Collision, ContactTiming};
use serde::{Deserialize, Serialize};

/// Time series recorded during a run (every `every` steps, and always at the last step).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Recording interval in steps.
    pub every: u64,
    /// Times, R/c.
    pub t: Vec<f64>,
    /// Impactor centre of mass, R.
    pub com: Vec<[f64; 2]>,
    /// Impactor centre-of-mass velocity, c.
    pub v_com: Vec<[f64; 2]>,
    /// Total wall/contact force on the impactor at the last force evaluation of the step, m c²/R.
    pub force: Vec<[f64; 2]>,
}

/// Positions of every point at one instant (for pictures such as Fig 2.10).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Time, R/c.
    pub t: f64,
    /// x coordinates, R.
    pub x: Vec<f64>,
    /// y coordinates, R.
    pub y: Vec<f64>,
}

impl Snapshot {
    /// The current positions of a simulation.
    pub fn of(sim: &Sim) -> Self {
        let (x, y) = crate::integrate::deinterleave(&sim.state.q);
        Self { t: sim.state.t, x, y }
    }
}

/// What to record during an impact run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunOptions {
    /// Record the trace every this many steps (≥ 1).
    pub record_every: u64,
    /// Take a position snapshot every this many steps (0 = only at the start and the end).
    pub snapshot_every: u64,
    /// Keep snapshots at all (they hold every point's position).
    pub snapshots: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self { record_every: 100, snapshot_every: 0, snapshots: false }
    }
}

/// What one impact gave.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImpactRecord {
    /// Steps taken.
    pub steps: u64,
    /// Time at the end of the run, R/c.
    pub t_end: f64,
    /// Time of separation (force exactly zero again), R/c.
    pub t_separation: f64,
    /// Velocities before and after.
    pub collision: Collision,
    /// Normal COR e (Eq 1.1).
    pub e: Option<f64>,
    /// Tangential COR β (Eq 1.2), `None` for a normal impact.
    pub beta: Option<f64>,
    /// Impulse from the wall, J = M Δv − ∫ body forces dt, m c.
    pub impulse: [f64; 2],
    /// μ = |J·t|/|J·n| (Ch. 5.2).
    pub mu: Option<f64>,
    /// Contact start/end from the force series (threshold 10⁻³ of the peak).
    pub timing: Option<ContactTiming>,
    /// Total energy at t = 0, m c².
    pub energy0: f64,
    /// Total energy at the end, m c².
    pub energy_end: f64,
    /// Largest relative energy error seen at the checks and at the end.
    pub max_energy_error: f64,
    /// Internal (vibrational) energy of the impactor after separation, m c².
    pub internal_energy_after: f64,
    /// The contacts after the first separation, counted when the stop rule asks
    /// (`StopRule::until_quiet`), else `None`.
    #[serde(default)]
    pub recontact: Option<Recontact>,
    /// The recorded series.
    pub trace: Trace,
    /// Position snapshots (first and last, plus every `snapshot_every` steps), if asked for.
    pub snapshots: Vec<Snapshot>,
}

/// The contacts that follow the first separation of a run continued with
/// `StopRule::until_quiet`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Recontact {
    /// Contact episodes (the wall force going from exactly zero to non-zero) after the first
    /// separation.
    pub count: u32,
    /// ∫ F dt of the wall force on the impactor over those episodes, m c (each step's force
    /// times its step).
    pub impulse: [f64; 2],
    /// The last time the wall force was non-zero, R/c.
    pub t_last: f64,
}

/// Runs until separation (or `stop.t_max`) and reduces the impact of body `impactor`.
///
/// The wall normal is +ŷ (all of the dissertation's walls are horizontal).
///
/// # Errors
/// [`SimError::NeverReaches`] or [`SimError::StartsInContact`] before the first step (see
/// [`check_approach`]); a [`crate::error::BlowUp`] if a check fails; [`SimError::NoSeparation`]
/// at `stop.t_max`.
pub fn run_impact(
    sim: &mut Sim,
    impactor: &str,
    stop: &StopRule,
    options: RunOptions,
) -> Result<ImpactRecord, SimError> {
    run_impact_observed(sim, impactor, stop, options, &mut |_| {})
}

/// Steps between two calls of the observer of [`run_impact_observed`].
pub const OBSERVE_EVERY: u64 = 1000;

/// [`run_impact`], calling `observe` with the simulation every [`OBSERVE_EVERY`] steps (a
/// progress bar reads `sim.state.t` against `stop.t_max`). The observer cannot change the run.
pub fn run_impact_observed(
    sim: &mut Sim,
    impactor: &str,
    stop: &StopRule,
    options: RunOptions,
    observe: &mut dyn FnMut(&Sim),
) -> Result<ImpactRecord, SimError> {
    let body = sim
        .body(impactor)
        .ok_or_else(|| ParamError::new("impactor", format!("no body is named `{impactor}`")))?
        .clone();
    check_approach(sim, &body)?;
    let idx = body.range.clone();
    let every = options.record_every.max(1);
    let mut snapshots = if options.snapshots { vec![Snapshot::of(sim)] } else { vec![] };
    let e0 = sim.ensure_energy0()?;
    let kin = |s: &Sim| {
        let p = s.state.split();
        BodyKinematics::of(&p.x, &p.y, &p.vx, &p.vy, s.model.mass(), &idx)
    };
    let k0 = kin(sim);
    // Body forces acting on the impactor (constant): subtracted from M Δv to get the wall's impulse.
    let mut f_body = [0.0, 0.0];
    for b in &sim.model.body_forces {
        let count = b.points.iter().filter(|&&p| idx.contains(&(p as usize))).count() as f64;
        f_body[0] += count * b.force[0];
        f_body[1] += count * b.force[1];
    }
    let t0 = sim.state.t;
    let mut trace = Trace { every, ..Default::default() };
    let (mut ft, mut fm) = (vec![t0], vec![0.0]);
    let mut touched = false;
    let mut t_sep = f64::NAN;
    // Counted only with `until_quiet`: contacts after the first separation.
    let mut re = Recontact { count: 0, impulse: [0.0, 0.0], t_last: f64::NAN };
    let mut in_contact = false;
    let record = |sim: &Sim, trace: &mut Trace, k: &BodyKinematics| {
        trace.t.push(sim.state.t);
        trace.com.push(k.com);
        trace.v_com.push(k.v_com);
        trace.force.push(sim.model.last_interaction().force);
    };
    record(sim, &mut trace, &k0);
    loop {
        let t_prev = sim.state.t;
        sim.advance()?;
        if sim.step % OBSERVE_EVERY == 0 {
            observe(sim);
        }
        let f = sim.model.last_interaction().force;
        let fmag = f[0].hypot(f[1]);
        ft.push(sim.state.t);
        fm.push(fmag);
        if sim.step % every == 0 {
            let k = kin(sim);
            record(sim, &mut trace, &k);
        }
        if options.snapshots && options.snapshot_every > 0 && sim.step % options.snapshot_every == 0 {
            snapshots.push(Snapshot::of(sim));
        }
        if fmag > 0.0 {
            touched = true;
            if stop.until_quiet {
                if !t_sep.is_nan() {
                    re.count += u32::from(!in_contact);
                    let h = sim.state.t - t_prev;
                    re.impulse[0] += f[0] * h;
                    re.impulse[1] += f[1] * h;
                }
                in_contact = true;
                re.t_last = sim.state.t;
            }
        } else {
            in_contact = false;
            if touched && t_sep.is_nan() && stop.at_separation {
                let k = kin(sim);
                if k.v_com[1] > 0.0 {
                    t_sep = sim.state.t;
                }
            }
        }
        let quiet_from = if stop.until_quiet { re.t_last } else { t_sep };
        let done_sep = !t_sep.is_nan() && sim.state.t >= quiet_from + stop.after;
        if done_sep || sim.state.t >= t0 + stop.t_max {
            break;
        }
    }
    if stop.at_separation && t_sep.is_nan() {
        // A state that went non-finite with the periodic checks off is a blow-up, not a
        // body that stayed on the wall.
        sim.check_finite()?;
        return Err(SimError::NoSeparation { t_max: stop.t_max, touched });
    }
    let k1 = kin(sim);
    if sim.step % every != 0 {
        record(sim, &mut trace, &k1);
    }
    if options.snapshots && snapshots.last().is_none_or(|l| l.t != sim.state.t) {
        snapshots.push(Snapshot::of(sim));
    }
    // The final state passes the same checks as the periodic ones: a run shorter than the
    // check interval (a large Δt) must not return a number from a state that blew up.
    sim.check_finite()?;
    let energy_end = if sim.checks.energy_every > 0 { sim.check_energy()? } else { sim.energy()? };
    if !energy_end.is_finite() {
        // With the energy checks off (dashpot scenes), a state whose energy overflowed is still a blow-up.
        return Err(sim.blow(Fault::NonFinite { what: "energy", point: 0 }).into());
    }
    let rel_end = sim.relative_energy_error(energy_end, e0);
    sim.max_energy_error = sim.max_energy_error.max(rel_end);
    let collision = Collision {
        v_before: k0.v_com,
        v_after: k1.v_com,
        omega_before: k0.omega(),
        omega_after: k1.omega(),
        radius: body.radius,
        normal: [0.0, 1.0],
    };
    let elapsed = sim.state.t - t0;
    let impulse = [
        k1.mass * (k1.v_com[0] - k0.v_com[0]) - f_body[0] * elapsed,
        k1.mass * (k1.v_com[1] - k0.v_com[1]) - f_body[1] * elapsed,
    ];
    let p = sim.state.split();
    let split = measure::kinetic_split(&p.x, &p.y, &p.vx, &p.vy, sim.model.mass(), &idx);
    let elastic = sim.model.springs.energy_within(&sim.state.q, idx.clone());
    // β is defined only when the contact point slides at release; a normal impact's
    // v_t^(c) is rounding noise (~1e-17), so require it to be a fraction 1e-9 of v_n.
    let tangential = match (collision.v_t_contact_before(), collision.v_n_before()) {
        (Some(vt), Some(vn)) => vt.abs() > 1e-9 * vn.abs(),
        _ => false,
    };
    Ok(ImpactRecord {
        steps: sim.step,
        t_end: sim.state.t,
        t_separation: t_sep,
        e: collision.e(),
        beta: if tangential { collision.beta() } else { None },
        collision,
        impulse,
        mu: measure::mu(impulse, [0.0, 1.0]),
        timing: measure::contact_timing(&ft, &fm, measure::DEFAULT_CONTACT_THRESHOLD).ok(),
        energy0: e0,
        energy_end,
        max_energy_error: sim.max_energy_error,
        internal_energy_after: split.internal(elastic),
        recontact: stop.until_quiet.then_some(re),
        trace,
        snapshots,
    })
}

/// Velocity and acceleration along +ŷ of the centre of mass of the points in `range` under
/// the constant body forces, c and c²/R.
fn drift(sim: &Sim, range: &std::ops::Range<usize>) -> (f64, f64) {
    let m = sim.model.mass();
    let mass: f64 = m[range.clone()].iter().sum();
    let momentum: f64 = range.clone().map(|i| m[i] * sim.state.v[2 * i + 1]).sum();
    let force: f64 = sim
        .model
        .body_forces
        .iter()
        .map(|b| b.force[1] * b.points.iter().filter(|&&p| range.contains(&(p as usize))).count() as f64)
        .sum();
    (momentum / mass, force / mass)
}

/// Largest energy a potential wall may hold on the impactor at t = 0, as a fraction of the
/// impactor's kinetic energy: the velocity before the impact, measured at t = 0, is then
/// off by less than ≈ 5·10⁻⁵ relative. (fig6_03 starts its disk at a0 y = 24, by design:
/// at 0.003 c its lowest point alone holds ≈ 1.2·10⁻⁶ of the kinetic energy.)
pub const START_ENERGY_RATIO: f64 = 1e-4;

/// Checks, before the first step, that the impact can happen and be measured:
///
/// - [`SimError::StartsInContact`] if the impactor already holds, in a potential wall's
///   range, more than [`START_ENERGY_RATIO`] of its kinetic energy: the velocity before the
///   impact would include the wall's push (a wall with a0 = 10⁻³⁰⁰ reaches everywhere).
/// - [`SimError::NeverReaches`] if the impactor has a fixed point (it is anchored, like a
///   wall), if nothing it can hit acts on it (a potential wall, or a surface contact whose
///   disk it is), or if its centre of mass neither moves toward the wall (v_y < 0) nor is
///   pushed toward it by the constant body forces. Walls are at rest in every scene, and
///   e and β are measured in the wall's frame.
///
/// The impactor's internal motion (temperature, rotation) does not count: it cannot carry
/// the centre of mass to the wall.
pub fn check_approach(sim: &Sim, body: &super::Body) -> Result<(), SimError> {
    use crate::forces::walls::WALL_CUTOFF;
    let range = body.range.clone();
    let name = body.name.clone();
    let m = sim.model.mass();
    let kinetic: f64 =
        range.clone().map(|i| 0.5 * m[i] * (sim.state.v[2 * i].powi(2) + sim.state.v[2 * i + 1].powi(2))).sum();
    for (k, w) in sim.model.walls.iter().enumerate() {
        let (mut u, mut lowest) = (0.0, f64::INFINITY);
        for &p in &w.points {
            let p = p as usize;
            let h = sim.state.y(p) - w.y_wall;
            if range.contains(&p) && w.a0 * h < WALL_CUTOFF {
                u += w.v0 * (-w.a0 * h).exp();
                lowest = lowest.min(h);
            }
        }
        if u > START_ENERGY_RATIO * kinetic {
            return Err(SimError::StartsInContact {
                body: name,
                what: format!("potential wall {k}"),
                detail: format!(
                    "its lowest point is {lowest:.4e} R above y_wall and the wall's energy there, {u:.3e} m c², is \
                     more than {START_ENERGY_RATIO:.0e} of its kinetic energy {kinetic:.3e} m c²; the wall's range \
                     is {WALL_CUTOFF}/a0 = {:.4e} R",
                    WALL_CUTOFF / w.a0
                ),
            });
        }
    }
    let fixed = range.clone().filter(|&i| sim.model.is_fixed(i)).count();
    if fixed > 0 {
        return Err(SimError::NeverReaches {
            body: name,
            why: format!(
                "{fixed} of its points are fixed (it is anchored, like a wall); the impactor is the free body \
                 that moves toward the wall"
            ),
        });
    }
    // What the impactor can hit: a potential wall acting on it, or a contact whose disk it is
    // (the other side of a contact is the wall, at rest: e and β are measured in its frame).
    let hits = sim.model.walls.iter().any(|w| w.points.iter().any(|&p| range.contains(&(p as usize))))
        || sim.model.contacts.iter().any(|c| c.disk_points().first().is_some_and(|&p| range.contains(&(p as usize))));
    let (v, a) = drift(sim, &range);
    if hits && (v < 0.0 || a < 0.0) {
        return Ok(());
    }
    let why = if !hits {
        "no potential wall acts on it and it is not the disk of a surface contact".to_string()
    } else {
        format!(
            "its centre of mass moves at v_y = {} c, away from the wall or not at all, and the constant forces \
             on it do not push it toward the wall (a_y = {} c²/R); give it a velocity toward the wall or a \
             gravity interaction",
            crate::error::num(v),
            crate::error::num(a)
        )
    };
    Err(SimError::NeverReaches { body: name, why })
}
