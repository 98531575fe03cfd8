//! # Fig. 5.6 — Eq. 5.10 with ζ = 0, η_t ρ = 0.014 c/R: a monotonic μ(Ψ₁) (Ch. 5.4)
//!
//! **Claim.** "By controlling ζ and η_tρ, Eq.(5.10) shows monotonic increase like the result of
//! Louge and Adams" (Fig. 5.6: ζ = 0, η_tρ = 0.014 c/R).
//!
//! **Computed (theory only, no runs).** Eq. 5.10,
//! μ = |ζ tan γ − η_tρ tan γ π (R/c) √ln(4c/(|v(0)| cos γ))| / (e + 1)
//! (`theory::louge_tilt::friction_eq5_10`), at |v(0)| = 0.1 c, on Ψ₁ = tan γ = 0.1 … 10 (the range
//! of Fig. 5.2; the figure's own range is not in the text). Eq. 5.10 needs e at each Ψ₁ ("e is the
//! cross point in Fig. 5.2"); Fig. 5.6 is a theory curve and its e is not stated, so it is
//! evaluated with the normal-impact value e = 0.95 of Ch. 5.2 held constant (series
//! `mu Eq5.10 e=0.95`) and, as a bracket, with e = 1.5 (`mu Eq5.10 e=1.5`, above any e the
//! dissertation reports). With ζ = 0 the bracket cannot change sign, so μ(e + 1) grows as
//! Ψ₁ √ln(40 √(1 + Ψ₁²)): monotonic for any e(Ψ₁) that does not grow faster than that.
//! Value `mu_psi1_6` = μ at Ψ₁ = 6 with e = 0.95 (no band: the figure's numbers are lost; it is
//! recorded for comparison with Fig. 5.4).
//!
//! **Fidelities.** Both: the same closed form (microseconds).
//!
//! **Reference data:** `reference-data/fig5_06.json`.

use crate::harness::{
    Curve, HarnessError, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::theory::louge_tilt::friction_eq5_10;

/// ζ of Fig. 5.6.
const ZETA: f64 = 0.0;
/// η_t ρ of Fig. 5.6, c/R.
const ETA_T_RHO: f64 = 0.014;
/// |v(0)|, c (Ch. 5.1).
const SPEED: f64 = 0.1;

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig5_06"
    }

    fn title(&self) -> &'static str {
        "Eq. 5.10 with zeta = 0, eta_t rho = 0.014 c/R (theory)"
    }

    fn claim(&self) -> &'static str {
        "With ζ = 0 and η_tρ = 0.014 c/R, Eq. 5.10 gives μ increasing monotonically with Ψ₁, like Louge and Adams' data."
    }

    fn runs(&self, _cfg: &RunConfig) -> Vec<RunSpec> {
        Vec::new()
    }

    fn reduce(&self, _cfg: &RunConfig, _runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let psi: Vec<f64> = (1..=100).map(|i| 0.1 * f64::from(i)).collect();
        let mut out = Outcome {
            plot: PlotSpec { x_label: "Ψ₁ = tan γ".into(), y_label: "μ (Eq. 5.10)".into(), ..Default::default() },
            ..Default::default()
        };
        for e in [0.95, 1.5] {
            let mu = psi
                .iter()
                .map(|&p| friction_eq5_10(p, SPEED, ZETA, ETA_T_RHO, e))
                .collect::<Result<Vec<f64>, _>>()
                .map_err(|err| fail(err.to_string()))?;
            let name = format!("mu Eq5.10 e={e}");
            let points = psi.iter().zip(&mu).filter_map(|(&x, &y)| Point::reduce(x, &[y])).collect();
            out.series.push(Series { name: name.clone(), quantity: "μ".into(), points });
            out.curves.push(Curve::line(name, psi.clone(), mu));
        }
        let mu6 = friction_eq5_10(6.0, SPEED, ZETA, ETA_T_RHO, 0.95).map_err(|err| fail(err.to_string()))?;
        out.values.insert("mu_psi1_6".into(), mu6);
        out.notes.push(format!(
            "Eq. 5.10 at ζ = {ZETA}, η_tρ = {ETA_T_RHO} c/R, |v(0)| = {SPEED} c, e = 0.95: μ(Ψ₁ = 6) = {mu6:.4}; \
             e is not given for Fig. 5.6 and is held constant (module docs)."
        ));
        Ok(out)
    }
}
