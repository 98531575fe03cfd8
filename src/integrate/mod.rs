//! Time integrators behind one interface. They know nothing of forces: they see a
//! [`Dynamics`] that turns positions and velocities into accelerations.
//!
//! | [`Method`] | order | force evaluations / step | symplectic | reference |
//! |---|---|---|---|---|
//! | `Rk4` | 4 | 4 | no | classical Runge–Kutta (the dissertation's Ch. 2 model A) |
//! | `VelocityVerlet` | 2 | 1 (first-same-as-last) | yes | Swope et al., J. Chem. Phys. 76, 637 (1982) |
//! | `ForestRuth` | 4 | 3 | yes | Forest & Ruth, Physica D 43, 105 (1990); Yoshida, Phys. Lett. A 150, 262 (1990) — the dissertation's "fourth order symplectic" (Ch. 3–5) |
//! | `Pefrl` | 4 | 4 | yes | Omelyan, Mryglod & Folk, Comput. Phys. Commun. 146, 188 (2002), position-extended Forest–Ruth-like; error constant ~100× smaller than Forest–Ruth |
//! | `Respa { inner }` | 2 | 1 slow + `inner` fast | yes | Tuckerman, Berne & Martyna, J. Chem. Phys. 97, 1990 (1992), impulse r-RESPA: velocity Verlet at Δt for the slow forces around `inner` velocity Verlet substeps of Δt/`inner` for the fast ones |
//!
//! The symplectic schemes are compositions of drifts (x += c h v) and kicks
//! (v += d h a(x, v)). With velocity-dependent forces (dashpots, Eq 6.2) the kick uses the
//! velocity at the start of the kick; the scheme is then no longer symplectic, which is
//! harmless for the damped static scenes that use dashpots.
//!
//! **Multiple time stepping.** `Respa` splits the forces through
//! [`Dynamics::slow_accelerations`] and [`Dynamics::fast_accelerations`]: for the spring
//! networks (`forces::Model`) the springs and body forces are slow and the walls and
//! disk–wall contacts (Eq 1.15, the stiff, fast-varying part) are fast. A step is a half kick
//! with the slow forces, `inner` velocity Verlet substeps with the fast ones, and a half kick
//! with the slow forces at the new positions. A `Dynamics` without a split (everything slow)
//! integrates as velocity Verlet at Δt.

mod passes;
mod state;
pub use state::{deinterleave, interleave, Split, State};

use crate::error::Fault;
use serde::{Deserialize, Serialize};

/// A mechanical system: maps (t, coordinates, velocities) to accelerations.
pub trait Dynamics {
    /// Writes the accelerations of every coordinate of `state` into `a` (overwriting it;
    /// `a.len() == state.dim()`).
    fn accelerations(&mut self, t: f64, state: &State, a: &mut [f64]) -> Result<(), Fault>;

    /// The slow part of [`Dynamics::accelerations`] for multiple time stepping
    /// ([`Method::Respa`]), overwriting `a`; slow + fast = all. Default: everything.
    fn slow_accelerations(&mut self, t: f64, state: &State, a: &mut [f64]) -> Result<(), Fault> {
        self.accelerations(t, state, a)
    }

    /// The fast part of [`Dynamics::accelerations`] (overwriting `a`). Default: nothing.
    fn fast_accelerations(&mut self, _t: f64, _state: &State, a: &mut [f64]) -> Result<(), Fault> {
        a.fill(0.0);
        Ok(())
    }

    /// For a system whose accelerations are its forces times fixed per-coordinate inverse
    /// masses (point masses): those inverse masses. Then the steppers fuse their passes over
    /// memory ([`Stepper::set_fused`]): they zero the force buffer inside the drift, call
    /// [`Dynamics::add_forces`], and scale by the inverse masses inside the kick, which gives
    /// the same bits as [`Dynamics::accelerations`] followed by the kick. Default: `None`
    /// (the steppers call `accelerations`).
    fn inverse_masses(&self) -> Option<&[f64]> {
        None
    }

    /// Adds the forces (not accelerations) at `state` to `f`, which holds zeros on entry;
    /// `accelerations` must equal these forces times [`Dynamics::inverse_masses`], coordinate
    /// by coordinate. Called only when `inverse_masses` is `Some`; the default delegates to
    /// `accelerations` (correct only for unit masses).
    fn add_forces(&mut self, t: f64, state: &State, f: &mut [f64]) -> Result<(), Fault> {
        self.accelerations(t, state, f)
    }
}

/// The integration scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Method {
    /// Classical 4th-order Runge–Kutta.
    Rk4,
    /// Velocity Verlet (2nd order, symplectic).
    VelocityVerlet,
    /// Forest–Ruth / Yoshida 4th-order symplectic (3 stages).
    ForestRuth,
    /// Omelyan–Mryglod–Folk PEFRL 4th-order symplectic (4 stages, smaller error constant).
    Pefrl,
    /// Impulse r-RESPA (2nd order, symplectic): velocity Verlet at the step for the slow forces,
    /// `inner` substeps for the fast ones (module doc). JSON: `{"respa": {"inner": 3}}`.
    Respa {
        /// Fast substeps per step (≥ 1; 1 is velocity Verlet).
        inner: u32,
    },
}

impl Method {
    /// All single-step methods, for sweeps (not [`Method::Respa`], which needs a force split).
    pub const ALL: [Method; 4] = [Method::Rk4, Method::VelocityVerlet, Method::ForestRuth, Method::Pefrl];

    /// Order of accuracy.
    pub fn order(self) -> u32 {
        match self {
            Method::VelocityVerlet | Method::Respa { .. } => 2,
            _ => 4,
        }
    }

    /// Force evaluations per step (velocity Verlet reuses the last one). r-RESPA counts only its
    /// one slow evaluation, which understates its cost: on Ch. 4's scene each of its `inner` fast
    /// evaluations (walls and contact) is ≈ 35 % of a full one (economy `ch4_respa`).
    pub fn force_evaluations(self) -> u32 {
        match self {
            Method::Rk4 | Method::Pefrl => 4,
            Method::ForestRuth => 3,
            Method::VelocityVerlet | Method::Respa { .. } => 1,
        }
    }

    /// Whether the scheme is symplectic (and time-reversible) for position-only forces.
    pub fn symplectic(self) -> bool {
        !matches!(self, Method::Rk4)
    }

    /// Short name used by the CLI and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::VelocityVerlet => "velocity_verlet",
            Method::ForestRuth => "forest_ruth",
            Method::Pefrl => "pefrl",
            Method::Respa { .. } => "respa",
        }
    }

    /// Parses a CLI/JSON name (`rk4`, `velocity_verlet`/`vv`, `forest_ruth`/`fr`, `pefrl`,
    /// `respa<K>` for r-RESPA with K ≥ 1 fast substeps, e.g. `respa3`).
    pub fn parse(s: &str) -> Option<Method> {
        if let Some(k) = s.strip_prefix("respa") {
            return k.parse().ok().filter(|&inner| inner >= 1).map(|inner| Method::Respa { inner });
        }
        match s {
            "rk4" => Some(Method::Rk4),
            "velocity_verlet" | "vv" | "verlet" => Some(Method::VelocityVerlet),
            "forest_ruth" | "fr" | "yoshida" | "symplectic4" => Some(Method::ForestRuth),
            "pefrl" => Some(Method::Pefrl),
            _ => None,
        }
    }

    /// Drift/kick coefficients of the symplectic compositions, as a sequence of
    /// (drift c_k, kick d_k) applied as x += c_k h v; v += d_k h a. A final drift follows.
    fn composition(self) -> (&'static [(f64, f64)], f64) {
        // Forest–Ruth: θ = 1/(2 − 2^{1/3}).
        const FR_T: f64 = 1.351_207_191_959_657_8;
        const FR: [(f64, f64); 3] =
            [(FR_T / 2.0, FR_T), ((1.0 - FR_T) / 2.0, 1.0 - 2.0 * FR_T), ((1.0 - FR_T) / 2.0, FR_T)];
        // PEFRL (Omelyan et al. 2002, Eq. 20 with their optimal ξ, λ, χ).
        const XI: f64 = 0.178_617_895_844_809_1;
        const LAMBDA: f64 = -0.212_341_831_062_605_4;
        const CHI: f64 = -0.066_264_582_669_818_49;
        const PE: [(f64, f64); 4] = [
            (XI, (1.0 - 2.0 * LAMBDA) / 2.0),
            (CHI, LAMBDA),
            (1.0 - 2.0 * (CHI + XI), LAMBDA),
            (CHI, (1.0 - 2.0 * LAMBDA) / 2.0),
        ];
        match self {
            Method::ForestRuth => (&FR, FR_T / 2.0),
            Method::Pefrl => (&PE, XI),
            _ => unreachable!("not a drift–kick composition"),
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Method::Respa { inner } => write!(f, "respa{inner}"),
            m => f.write_str(m.name()),
        }
    }
}

/// Advances a [`State`] by one step of a [`Method`], owning the scratch buffers so that
/// stepping allocates nothing. Every update is one pass over the flat vectors.
#[derive(Clone, Debug)]
pub struct Stepper {
    method: Method,
    a: Vec<f64>,
    /// r-RESPA: the fast accelerations (empty for the other methods).
    fast: Vec<f64>,
    /// Velocity Verlet and r-RESPA: `a` (and `fast`) hold a(x_n) from the previous step.
    cached: bool,
    /// Whether the passes are fused where the dynamics allows ([`Stepper::set_fused`]).
    fused: bool,
    /// The fused compositions and RK4: `a` holds zeros (the last pass cleared it).
    zeroed: bool,
    // RK4 scratch: stage state and accumulated increments.
    k: Option<Box<Rk4Scratch>>,
}

#[derive(Clone, Debug)]
struct Rk4Scratch {
    stage: State,
    dq: Vec<f64>,
    dv: Vec<f64>,
}

impl Stepper {
    /// A stepper for `n` points (2n coordinates).
    pub fn new(method: Method, n: usize) -> Self {
        Self::with_dim(method, 2 * n)
    }

    /// A stepper for a state of `dim` generalised coordinates.
    pub fn with_dim(method: Method, dim: usize) -> Self {
        let k = (method == Method::Rk4)
            .then(|| Box::new(Rk4Scratch { stage: State::with_dim(dim), dq: vec![0.0; dim], dv: vec![0.0; dim] }));
        let fast = if matches!(method, Method::Respa { .. }) { vec![0.0; dim] } else { Vec::new() };
        Self { method, a: vec![0.0; dim], fast, cached: false, fused: true, zeroed: false, k }
    }

    /// Whether to fuse the passes over memory (default `true`): with a [`Dynamics`] that
    /// reports [`Dynamics::inverse_masses`], velocity Verlet, the compositions and RK4 zero
    /// the force buffer inside their last pass and scale forces by the inverse masses inside
    /// the next, instead of separate zeroing and scaling passes. The results are the same
    /// bits either way (tested); `false` runs the separate passes, for benchmarks.
    pub fn set_fused(&mut self, fused: bool) {
        self.fused = fused;
        self.cached = false;
        self.zeroed = false;
    }

    /// Whether the passes are fused (see [`Stepper::set_fused`]).
    pub fn fused(&self) -> bool {
        self.fused
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Forget cached accelerations (call after changing the state from outside).
    pub fn invalidate(&mut self) {
        self.cached = false;
    }

    /// One step of length `dt`. On error the state is left mid-step (the caller stops).
    pub fn step<D: Dynamics + ?Sized>(&mut self, dynamics: &mut D, s: &mut State, dt: f64) -> Result<(), Fault> {
        assert_eq!(s.dim(), self.a.len(), "stepper built for another dimension");
        let fused = self.fused && dynamics.inverse_masses().is_some_and(|w| w.len() == s.dim());
        match self.method {
            Method::VelocityVerlet if fused => self.step_verlet_fused(dynamics, s, dt),
            Method::VelocityVerlet => self.step_verlet(dynamics, s, dt),
            Method::Rk4 if fused => self.step_rk4_fused(dynamics, s, dt),
            Method::Rk4 => self.step_rk4(dynamics, s, dt),
            Method::ForestRuth | Method::Pefrl if fused => self.step_composition_fused(dynamics, s, dt),
            Method::ForestRuth | Method::Pefrl => self.step_composition(dynamics, s, dt),
            Method::Respa { inner } => self.step_respa(dynamics, s, dt, inner.max(1)),
        }
    }

    /// [`Stepper::step_verlet`] with the zeroing folded into the drift and the scaling by the
    /// inverse masses into the closing kick: two light passes instead of four, same bits.
    fn step_verlet_fused<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        if !self.cached {
            d.accelerations(s.t, s, &mut self.a)?;
        }
        self.cached = false;
        let hh = 0.5 * h;
        passes::kick_drift_zero(&mut s.q, &mut s.v, &mut self.a, hh, h);
        s.t += h;
        self.zeroed = true;
        forces_into(&mut self.a, &mut self.zeroed, d, s.t, s)?;
        let w = d.inverse_masses().expect("fused only with inverse masses");
        passes::scale_kick(&mut s.v, &mut self.a, w, hh);
        self.cached = true;
        Ok(())
    }

    /// [`Stepper::step_composition`] with each stage's scaling by the inverse masses and the
    /// next stage's zeroing folded into its kick–drift pass: one light pass a stage, same bits.
    fn step_composition_fused<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        let (stages, last) = self.method.composition();
        let t0 = s.t;
        let mut c_sum = 0.0;
        axpy(&mut s.q, &s.v, stages[0].0 * h);
        for (k, &(c, kick)) in stages.iter().enumerate() {
            c_sum += c;
            s.t = t0 + c_sum * h;
            forces_into(&mut self.a, &mut self.zeroed, d, s.t, s)?;
            let w = d.inverse_masses().expect("fused only with inverse masses");
            let next = stages.get(k + 1).map_or(last, |st| st.0) * h;
            let kh = kick * h;
            passes::scaled_kick_drift_zero(&mut s.q, &mut s.v, &mut self.a, w, kh, next);
            self.zeroed = true;
        }
        s.t = t0 + h;
        Ok(())
    }

    /// [`Stepper::step_rk4`] with each stage's scaling, accumulation, next stage state and
    /// zeroing in one pass: same bits.
    fn step_rk4_fused<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        let t0 = s.t;
        let k = self.k.as_mut().expect("RK4 scratch");
        let (a, zeroed) = (&mut self.a, &mut self.zeroed);
        forces_into(a, zeroed, d, t0, s)?;
        // Stage 1: k1 = (v0, a0); the stage-2 state is y0 + h/2 k1.
        {
            let w = d.inverse_masses().expect("fused only with inverse masses");
            let st = &mut k.stage;
            passes::rk4_first(&s.q, &s.v, a, w, &mut k.dq, &mut k.dv, &mut st.q, &mut st.v, 0.5 * h);
            *zeroed = true;
        }
        // Stages 2–4 at c = 1/2, 1/2, 1 with weights 2, 2, 1; the next stage at c = 1/2, 1, none.
        let h6 = h / 6.0;
        for (c, wt, next) in [(0.5, 2.0, Some(0.5)), (0.5, 2.0, Some(1.0)), (1.0, 1.0, None)] {
            k.stage.t = t0 + c * h;
            forces_into(a, zeroed, d, k.stage.t, &k.stage)?;
            let w = d.inverse_masses().expect("fused only with inverse masses");
            let st = &mut k.stage;
            match next {
                Some(cn) => {
                    passes::rk4_middle(&s.q, &s.v, a, w, &mut k.dq, &mut k.dv, &mut st.q, &mut st.v, wt, cn * h)
                }
                None => passes::rk4_last(&mut s.q, &mut s.v, a, w, &mut k.dq, &mut k.dv, &st.v, wt, h6),
            }
            *zeroed = true;
        }
        s.t = t0 + h;
        Ok(())
    }

    /// Impulse r-RESPA: slow half kick, `k` velocity Verlet substeps of h/k with the fast
    /// forces, slow half kick at the new positions (module doc).
    fn step_respa<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64, k: u32) -> Result<(), Fault> {
        if !self.cached {
            d.slow_accelerations(s.t, s, &mut self.a)?;
            d.fast_accelerations(s.t, s, &mut self.fast)?;
        }
        self.cached = false;
        let hh = 0.5 * h;
        axpy(&mut s.v, &self.a, hh);
        let (t0, dl) = (s.t, h / f64::from(k));
        let half = 0.5 * dl;
        for j in 1..=k {
            for ((q, v), a) in s.q.iter_mut().zip(s.v.iter_mut()).zip(&self.fast) {
                *v += half * a;
                *q += dl * *v;
            }
            s.t = t0 + f64::from(j) * dl;
            d.fast_accelerations(s.t, s, &mut self.fast)?;
            axpy(&mut s.v, &self.fast, half);
        }
        s.t = t0 + h;
        d.slow_accelerations(s.t, s, &mut self.a)?;
        axpy(&mut s.v, &self.a, hh);
        self.cached = true;
        Ok(())
    }

    fn step_verlet<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        if !self.cached {
            d.accelerations(s.t, s, &mut self.a)?;
        }
        let hh = 0.5 * h;
        // Fused half kick and drift: one pass over memory.
        for ((q, v), a) in s.q.iter_mut().zip(s.v.iter_mut()).zip(&self.a) {
            *v += hh * a;
            *q += h * *v;
        }
        s.t += h;
        // Kick with the new a (velocities at the half step, for velocity-dependent forces).
        let r = d.accelerations(s.t, s, &mut self.a);
        self.cached = r.is_ok();
        r?;
        axpy(&mut s.v, &self.a, hh);
        Ok(())
    }

    fn step_composition<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        let (stages, last) = self.method.composition();
        let t0 = s.t;
        let mut c_sum = 0.0;
        // Drift of the first stage alone; afterwards each kick is fused with the next drift.
        axpy(&mut s.q, &s.v, stages[0].0 * h);
        for (k, &(c, kick)) in stages.iter().enumerate() {
            c_sum += c;
            s.t = t0 + c_sum * h;
            d.accelerations(s.t, s, &mut self.a)?;
            let next = stages.get(k + 1).map_or(last, |st| st.0) * h;
            let kh = kick * h;
            for ((q, v), a) in s.q.iter_mut().zip(s.v.iter_mut()).zip(&self.a) {
                *v += kh * a;
                *q += next * *v;
            }
        }
        s.t = t0 + h;
        Ok(())
    }

    fn step_rk4<D: Dynamics + ?Sized>(&mut self, d: &mut D, s: &mut State, h: f64) -> Result<(), Fault> {
        // x' = v, v' = a(t, x, v). k_j = (v_j, a_j) at stage j; stage j+1 sits at
        // y0 + c_{j+1} h k_j with c = (1/2, 1/2, 1); weights (1, 2, 2, 1)/6.
        let k = self.k.as_mut().expect("RK4 scratch");
        let a = &mut self.a;
        let t0 = s.t;
        d.accelerations(t0, s, a)?;
        let st = &mut k.stage;
        st.v.copy_from_slice(&s.v);
        k.dq.copy_from_slice(&s.v);
        k.dv.copy_from_slice(a);
        for (c, w) in [(0.5, 2.0), (0.5, 2.0), (1.0, 1.0)] {
            let ch = c * h;
            for i in 0..s.q.len() {
                let vp = st.v[i];
                st.q[i] = s.q[i] + ch * vp;
                st.v[i] = s.v[i] + ch * a[i];
            }
            st.t = t0 + ch;
            d.accelerations(st.t, st, a)?;
            for i in 0..s.q.len() {
                k.dq[i] += w * st.v[i];
                k.dv[i] += w * a[i];
            }
        }
        let h6 = h / 6.0;
        axpy(&mut s.q, &k.dq, h6);
        axpy(&mut s.v, &k.dv, h6);
        s.t = t0 + h;
        Ok(())
    }
}

/// Forces at `s` into `a`, which is zeroed first unless the last fused pass left it so
/// (`zeroed`); `zeroed` is false afterwards (the buffer holds forces, or garbage on error).
fn forces_into<D: Dynamics + ?Sized>(
    a: &mut [f64],
    zeroed: &mut bool,
    d: &mut D,
    t: f64,
    s: &State,
) -> Result<(), Fault> {
    if !*zeroed {
        a.fill(0.0);
    }
    *zeroed = false;
    d.add_forces(t, s, a)
}

/// y += h x.
#[inline]
fn axpy(y: &mut [f64], x: &[f64], h: f64) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += h * x;
    }
}
