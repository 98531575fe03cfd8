//! A built scene, ready to step: the model, the state, the stepper, and the checks that
//! turn a blow-up into a typed error.

use crate::error::{BlowUp, Fault};
use crate::forces::Model;
use crate::integrate::{Method, State, Stepper};
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// One body of a scene: a contiguous range of the global point arrays.
#[derive(Clone, Debug)]
pub struct Body {
    /// Name from the scene.
    pub name: String,
    /// Its points in the global arrays.
    pub range: Range<usize>,
    /// Global indices of its boundary loop (counter-clockwise).
    pub boundary: Vec<u32>,
    /// Global indices of its top surface chain (walls).
    pub top: Vec<u32>,
    /// Its triangles (global indices), counter-clockwise at build time.
    pub triangles: Vec<[u32; 3]>,
    /// Nominal radius (disks) or 0, R.
    pub radius: f64,
    /// Nominal spacing of its lattice, R.
    pub spacing: f64,
}

impl Body {
    /// Global indices of all its points.
    pub fn indices(&self) -> Vec<u32> {
        (self.range.start as u32..self.range.end as u32).collect()
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.range.len()
    }

    /// Whether the body has no points.
    pub fn is_empty(&self) -> bool {
        self.range.is_empty()
    }
}

/// Run-time safety checks. A failed check stops the run with a [`BlowUp`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Checks {
    /// Check positions and velocities for NaN/∞ every this many steps (a non-finite
    /// value never becomes finite again, so nothing is missed; the step reported is the
    /// step at which it was detected).
    pub finite_every: u64,
    /// Compute the total energy every this many steps (0 = never).
    pub energy_every: u64,
    /// Stop when |E − E0|/|E0| exceeds this (∞ = never). Dashpots and body forces that
    /// do work make the energy change legitimately: scenes with them set ∞.
    pub energy_bound: f64,
    /// Check triangles for inversion every this many steps (0 = never).
    pub inversion_every: u64,
}

impl Default for Checks {
    fn default() -> Self {
        Self { finite_every: 10, energy_every: 200, energy_bound: 1e-2, inversion_every: 0 }
    }
}

/// A scene built and ready to step.
#[derive(Debug)]
pub struct Sim {
    /// Forces and masses.
    pub model: Model,
    /// Positions and velocities.
    pub state: State,
    /// The integrator and its scratch.
    pub stepper: Stepper,
    /// Time step, R/c.
    pub dt: f64,
    /// The bodies.
    pub bodies: Vec<Body>,
    /// Checks.
    pub checks: Checks,
    /// Steps taken.
    pub step: u64,
    /// Total energy at t = 0 (None until measured).
    pub energy0: Option<f64>,
    /// Largest relative energy error seen at the checks.
    pub max_energy_error: f64,
    /// Smallest energy scale of the relative energy error, m c²: [`ENERGY_FLOOR`] × the total
    /// mass (see [`Sim::relative_energy_error`]).
    pub energy_floor: f64,
}

/// Floor of the energy scale of the relative energy error, per unit of mass, c²: the kinetic
/// energy per unit mass of a speed of 1.4·10⁻⁶ c. A scene whose total energy E0 is near 0
/// (a body at rest, E0 ≈ 10⁻¹⁹ m c² of rounding) would otherwise read its rounding as an
/// error of order 1; every impact the project runs has E0 orders of magnitude above it.
pub const ENERGY_FLOOR: f64 = 1e-12;

impl Sim {
    /// Assembles a simulation. `dt` must be positive and finite (checked by the scene builder).
    pub fn new(model: Model, state: State, method: Method, dt: f64, bodies: Vec<Body>, checks: Checks) -> Self {
        let n = state.len();
        let energy_floor = ENERGY_FLOOR * model.mass().iter().sum::<f64>();
        Self {
            model,
            state,
            stepper: Stepper::new(method, n),
            dt,
            bodies,
            checks,
            step: 0,
            energy0: None,
            max_energy_error: 0.0,
            energy_floor,
        }
    }

    /// |e − e0| / max(|e0|, [`Sim::energy_floor`]): the energy error of the checks.
    pub fn relative_energy_error(&self, e: f64, e0: f64) -> f64 {
        ((e - e0) / e0.abs().max(self.energy_floor).max(f64::MIN_POSITIVE)).abs()
    }

    /// Body by name.
    pub fn body(&self, name: &str) -> Option<&Body> {
        self.bodies.iter().find(|b| b.name == name)
    }

    /// `fault`, at this step and time: the typed error a failed check returns.
    pub fn blow(&self, fault: Fault) -> BlowUp {
        BlowUp { fault, step: self.step, t: self.state.t, dt: self.dt }
    }

    /// Total energy now.
    pub fn energy(&mut self) -> Result<f64, BlowUp> {
        let s = &self.state;
        match self.model.energy(s) {
            Ok(e) => Ok(e),
            Err(f) => Err(self.blow(f)),
        }
    }

    /// Measures E0 if not yet done.
    pub fn ensure_energy0(&mut self) -> Result<f64, BlowUp> {
        if let Some(e) = self.energy0 {
            return Ok(e);
        }
        let e = self.energy()?;
        if !e.is_finite() {
            return Err(self.blow(Fault::NonFinite { what: "energy", point: 0 }));
        }
        self.energy0 = Some(e);
        Ok(e)
    }

    /// One step with the checks.
    pub fn advance(&mut self) -> Result<(), BlowUp> {
        if self.step == 0 && self.energy0.is_none() && self.checks.energy_every > 0 {
            self.ensure_energy0()?;
        }
        if let Err(f) = self.stepper.step(&mut self.model, &mut self.state, self.dt) {
            self.step += 1;
            return Err(self.blow(f));
        }
        self.step += 1;
        let c = self.checks;
        if c.finite_every > 0 && self.step % c.finite_every == 0 {
            self.check_finite()?;
        }
        if c.energy_every > 0 && self.step % c.energy_every == 0 {
            self.check_energy()?;
        }
        if c.inversion_every > 0 && self.step % c.inversion_every == 0 {
            self.check_inversion()?;
        }
        Ok(())
    }

    /// Stops with a typed error if any coordinate or velocity is NaN or infinite.
    pub fn check_finite(&self) -> Result<(), BlowUp> {
        let s = &self.state;
        // One vectorisable sum; NaN/∞ anywhere makes it non-finite (overflow too).
        let sum: f64 = s.q.iter().chain(&s.v).map(|v| v * 0.0).sum();
        if sum == 0.0 {
            return Ok(());
        }
        let (point, what) = s.first_non_finite().unwrap_or((0, "position"));
        Err(self.blow(Fault::NonFinite { what, point }))
    }

    /// Updates the energy error and stops if it is above the bound; returns the energy.
    pub fn check_energy(&mut self) -> Result<f64, BlowUp> {
        let e0 = self.ensure_energy0()?;
        let e = self.energy()?;
        let rel = self.relative_energy_error(e, e0);
        if !rel.is_finite() {
            return Err(self.blow(Fault::NonFinite { what: "energy", point: 0 }));
        }
        self.max_energy_error = self.max_energy_error.max(rel);
        if rel > self.checks.energy_bound {
            return Err(self.blow(Fault::EnergyDrift { rel, bound: self.checks.energy_bound }));
        }
        Ok(e)
    }

    /// Stops if any triangle of any body has turned over.
    pub fn check_inversion(&self) -> Result<(), BlowUp> {
        let s = &self.state;
        for b in &self.bodies {
            for t in &b.triangles {
                let [a, bb, c] = t.map(|k| k as usize);
                let area2 = (s.x(bb) - s.x(a)) * (s.y(c) - s.y(a)) - (s.x(c) - s.x(a)) * (s.y(bb) - s.y(a));
                if area2 <= 0.0 {
                    return Err(self.blow(Fault::Inverted { a, b: bb, c }));
                }
            }
        }
        Ok(())
    }
}
