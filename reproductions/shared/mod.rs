//! Code shared by several cases, not cases themselves (no reference data): the run plans
//! and reductions of the pools `ch4`, `ch5` and `ch6`, the factorial designs of the sensitivity
//! studies, the work–precision reduction, and our
//! random lattice's measured elastic constants.

pub mod ch4;
pub mod ch5;
pub mod ch6;
pub mod economies;
pub mod factorial;
pub mod wp;

use crate::harness::{Fidelity, RunConfig};

/// Lattice (scene) seed of sample `s`: the base seed's block of 1000 (`1000·seed + s`), so that
/// sample s of a base seed is the same lattice in every case and pool that uses it.
pub fn lattice_seed(cfg: &RunConfig, s: u64) -> u64 {
    cfg.seed.wrapping_mul(1000).wrapping_add(s)
}

/// Samples per point: `quick` or `full` by fidelity, unless `--samples` overrides.
pub fn samples(cfg: &RunConfig, quick: usize, full: usize) -> u64 {
    match cfg.fidelity {
        Fidelity::Quick => cfg.samples_or(quick) as u64,
        Fidelity::Full => cfg.samples_or(full) as u64,
    }
}

/// Name of the present reading's variant in Figs 4.5–4.7 and 5.2–5.7 (the surfaces every run used
/// before 2026-12-21, kept beside the literal reading the entries judge): its values are
/// `<value>_present` ([`merge_variant`]).
pub const PRESENT_NAME: &str = "present";

/// Merges the outcome `variant` of a named variant (a reading kept beside the one the entries
/// judge) into `out`: its values, fits, pending quantities and discrete flags as
/// `<key>_<name>`, its series and curves with ` (<name>)` appended to their names, its notes
/// prefixed with the variant's name. Its plot and bars are dropped.
pub fn merge_variant(out: &mut crate::harness::Outcome, variant: crate::harness::Outcome, name: &str) {
    let key = |k: &str| format!("{k}_{name}");
    out.values.extend(variant.values.into_iter().map(|(k, v)| (key(&k), v)));
    out.fits.extend(variant.fits.into_iter().map(|(k, v)| (key(&k), v)));
    out.pending.extend(variant.pending.into_iter().map(|(k, v)| (key(&k), v)));
    out.discrete.extend(variant.discrete.iter().map(|k| key(k)));
    out.series.extend(variant.series.into_iter().map(|mut s| {
        s.name = format!("{} ({name})", s.name);
        s
    }));
    out.curves.extend(variant.curves.into_iter().map(|mut c| {
        c.name = format!("{} ({name})", c.name);
        c
    }));
    out.notes.extend(variant.notes.into_iter().map(|n| format!("Variant `{name}`: {n}")));
}

/// Poisson's ratio of our random lattice, measured by `fig4_03` at full fidelity (10 bands of
/// 348 points: ν = 0.253 ± 0.009). The Ch. 4–6 cases evaluate their theories with it beside the
/// dissertation's ν = 0.075; the test below holds it to fig4_03's committed result.
pub const RANDOM_LATTICE_NU: f64 = 0.253;
/// Young's modulus of our random lattice over the spring constant k = k_a m c²/ℓ² (bond-length
/// units, `src/lib.rs`), measured by `fig4_03` at full fidelity: E/k = 1.113 ± 0.030.
pub const RANDOM_LATTICE_E_OVER_K: f64 = 1.113;
/// Young's modulus of our random lattice in the bond-length reading, m c²/R², measured by
/// `fig4_03` at full fidelity (the 1600-point density of Ch. 4: E = 392 ± 11).
pub const RANDOM_LATTICE_E: f64 = 392.0;
/// The dissertation's Young's modulus of its random lattice, m c²/R² (Ch. 4.1: "E = (9.54 ± 0.231)
/// × 10³"; Ch. 5.1 quotes the same).
pub const DISSERTATION_E: f64 = 9.54e3;

#[cfg(test)]
mod tests {
    use super::*;

    /// The constants are fig4_03's measurement, not numbers of their own: each lies within
    /// one standard error of the committed full-fidelity result (rerun fig4_03 --full and
    /// update them together if the lattice changes).
    #[test]
    fn lattice_constants_are_fig4_03s_measurement() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/results/fig4_03/full/case.json");
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let case: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
        let v = |k: &str| case["outcome"]["values"][k].as_f64().unwrap_or_else(|| panic!("{path}: no `{k}`"));
        assert!((RANDOM_LATTICE_NU - v("poisson")).abs() <= v("poisson_se"), "ν = {}", v("poisson"));
        let (e, se) = (v("young_over_k"), v("young_over_k_se"));
        assert!((RANDOM_LATTICE_E_OVER_K - e).abs() <= se, "E/k = {e}");
        let (e, se) = (v("young"), v("young_se"));
        assert!((RANDOM_LATTICE_E - e).abs() <= se, "E = {e}");
    }
}
