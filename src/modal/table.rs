//! The mode table for the CLI and the mode sets of Ch. 2.1.2 (N = 437, 1189).

use super::roots::{first_roots, roots_n, Root, RootKind, GRID_STEP};
use super::shape::{Family, Mode};
use crate::error::ParamError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One row of [`ModeTable`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeEntry {
    /// Angular order n.
    pub n: u32,
    /// Radial index l (0 = lowest positive root of Eq 2.5 for this n).
    pub l: u32,
    /// κ = k_{n,l} R, the longitudinal wavenumber times R.
    #[serde(rename = "kR")]
    pub kr: f64,
    /// ω_{n,l} R / c with c = √(E/ρ) (the dissertation's c, Fig. 2.2): κ/√(1−ν²).
    #[serde(rename = "omega_R_over_c")]
    pub omega_r_over_c: f64,
}

/// The roots of Eq 2.5 (corrected) for n = 0 … nmax, l = 0 … lmax.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeTable {
    /// Poisson ratio.
    pub nu: f64,
    /// Rows ordered by n, then l.
    pub modes: Vec<ModeEntry>,
}

/// Largest angular order accepted (J_n(x) stays representable on the scan grid).
pub const NMAX_LIMIT: usize = 200;

/// Largest |ν| accepted. The 2D Poisson ratio lies in (−1, 1); toward ±1 the roots crowd
/// to kR = 0 and the determinant cancels. Test `extreme_poisson_ratios_lose_no_root` checks
/// the scan against a 20× finer one from a tenth of its start up to |ν| = 0.9999 (roots to
/// 10⁻⁹ relative for −0.99 ≤ ν ≤ 0.9999, 10⁻⁵ down to ν = −0.9999); beyond, at ν = −0.99999999, the
/// lowest root of order 200 lies where J_200 underflows and would be lost.
pub const NU_LIMIT: f64 = 0.9999;

pub(crate) fn check_nu(nu: f64) -> Result<(), ParamError> {
    if !(nu.is_finite() && nu.abs() <= NU_LIMIT) {
        return Err(ParamError::new(
            "nu",
            format!(
                "{nu}: the 2D Poisson ratio must lie in (−1, 1), and the root scan is verified for \
                 |ν| ≤ {NU_LIMIT}"
            ),
        ));
    }
    Ok(())
}

fn check_nmax(nmax: usize) -> Result<(), ParamError> {
    if nmax > NMAX_LIMIT {
        return Err(ParamError::new("nmax", format!("{nmax}: at most {NMAX_LIMIT}")));
    }
    Ok(())
}

/// The eigenvalues k_{n,l} R of the free disk for 0 ≤ n ≤ nmax and 0 ≤ l ≤ lmax, each n
/// with its lmax + 1 lowest positive roots of Eq 2.5, none skipped, none doubled. For n = 0
/// the roots of Eq 2.5 are the radial (breathing) and the torsional roots interleaved; the
/// rigid-body modes (κ = 0) are not rows (see [`Mode::rigid_modes`]).
///
/// ω is reported as ω R / c with **c = √(E/ρ)**, the dissertation's unit (Fig. 2.2, and
/// ω_{n,l} = k_{n,l} √(E/(ρ(1−ν²))) after Eq 2.5): ω R / c = κ / √(1 − ν²). The longitudinal
/// (plane-stress P-wave) speed is c_L = c/√(1−ν²), so κ itself is ω R / c_L.
///
/// # Errors
/// `nu` outside (−1, 1); `nmax` > [`NMAX_LIMIT`]; `lmax` > 10 000.
pub fn mode_table(nu: f64, nmax: usize, lmax: usize) -> Result<ModeTable, ParamError> {
    check_nu(nu)?;
    check_nmax(nmax)?;
    if lmax > 10_000 {
        return Err(ParamError::new("lmax", format!("{lmax}: at most 10000")));
    }
    let per_n: Vec<Vec<ModeEntry>> = (0..=nmax as u32)
        .into_par_iter()
        .map(|n| {
            first_roots(n, nu, lmax + 1)
                .into_iter()
                .map(|r| ModeEntry { n, l: r.l, kr: r.x, omega_r_over_c: r.x / (1.0 - nu * nu).sqrt() })
                .collect()
        })
        .collect();
    Ok(ModeTable { nu, modes: per_n.into_iter().flatten().collect() })
}

/// The mode counts of Ch. 2.1.2: (n_max, N) = (30, 437) and (50, 1189).
pub const DISSERTATION_MODE_SETS: [(u32, usize); 2] = [(30, 437), (50, 1189)];

/// All elastic modes of the family of Eq 2.4 ([`Family::Cos`]: u_r ∝ cos nφ, u_φ ∝ sin nφ,
/// the modes that are even about the line of impact and so the only ones a normal impact
/// excites; for n = 0 only the radial roots) with n ≤ nmax and κ = kR ≤ `kr_max`, ordered
/// by frequency (ties by n). The rigid translation is the centre-of-mass coordinate y_0.
///
/// # Errors
/// `nu` outside (−1, 1); `nmax` > [`NMAX_LIMIT`]; `kr_max` not positive and finite.
pub fn select_modes_cutoff(nu: f64, nmax: u32, kr_max: f64) -> Result<Vec<Mode>, ParamError> {
    check_nu(nu)?;
    check_nmax(nmax as usize)?;
    if !(kr_max.is_finite() && kr_max > 0.0) {
        return Err(ParamError::new("kr_max", format!("{kr_max}: must be positive and finite")));
    }
    let mut roots = cos_roots(nu, nmax, kr_max);
    roots.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.n.cmp(&b.n)));
    Ok(to_modes(&roots, nu))
}

/// Roots of Eq 2.5 with n ≤ nmax and kR ≤ kr_max that have a [`Family::Cos`] mode (all but
/// the n = 0 torsional ones).
fn cos_roots(nu: f64, nmax: u32, kr_max: f64) -> Vec<Root> {
    let per_n: Vec<Vec<Root>> = (0..=nmax)
        .into_par_iter()
        .map(|n| {
            roots_n(n, nu, kr_max, usize::MAX, GRID_STEP)
                .into_iter()
                .filter(|r| r.kind != RootKind::Torsional)
                .collect()
        })
        .collect();
    per_n.into_iter().flatten().collect()
}

fn to_modes(roots: &[Root], nu: f64) -> Vec<Mode> {
    roots
        .par_iter()
        .map(|r| *Mode::from_root(r, nu).iter().find(|m| m.family == Family::Cos).expect("root has a cos mode"))
        .collect()
}

/// The `count` lowest-frequency modes of the family of Eq 2.4 with n ≤ nmax (see
/// [`select_modes_cutoff`]); equivalently all such modes below a frequency cutoff κ_c
/// between the count-th and the (count+1)-th frequency.
///
/// **The rule behind N = 437 (n ≤ 30) and N = 1189 (n ≤ 50).** The dissertation gives only
/// the counts. Counting the modes of Eq 2.4 (one per root (n, l) for n ≥ 1, the radial
/// roots for n = 0) with n ≤ n_max below a cutoff kR ≤ κ_c gives exactly 437 for
/// 30.4405 ≤ κ_c < 30.4995 and exactly 1189 for 50.6429 ≤ κ_c < 50.6563 (ν = 1/3): a
/// frequency cutoff just above kR = n_max (ω R/c ≈ 32.3 and 53.7). No parameter-free
/// cutoff found reproduces both: kR ≤ n_max gives 424 and 1166; counting all roots of
/// Eq 2.5 (adding the n = 0 torsional roots, which Eq 2.4 cannot represent) with kR ≤ n_max
/// gives 439 and 1192; counting both angular families gives 854 and 2342; rectangular
/// sets l < L give multiples of 31 or 51 plus the n = 0 column and never hit either count.
/// So this function takes the count as given and keeps the lowest frequencies.
///
/// # Errors
/// As [`select_modes_cutoff`]; `count` larger than the number of modes below kR = 4 n_max + 40.
pub fn select_modes(nu: f64, nmax: u32, count: usize) -> Result<Vec<Mode>, ParamError> {
    // Weyl: the family has ≈ κ²/2 modes below κ for ν = 1/3, and at most ≈ n_max+1 per unit of κ
    // once κ > n_max; start from a generous cutoff and grow it.
    check_nu(nu)?;
    check_nmax(nmax as usize)?;
    // ≈ 0.46 κ² such modes below κ (ν = 1/3; Weyl), so start just above that and grow.
    let mut kc = 1.5 * (count as f64).sqrt() + 3.0;
    loop {
        let mut roots = cos_roots(nu, nmax, kc);
        if roots.len() > count {
            roots.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.n.cmp(&b.n)));
            roots.truncate(count);
            return Ok(to_modes(&roots, nu));
        }
        if kc > 4.0 * nmax as f64 + 40.0 + (2.0 * count as f64).sqrt() {
            return Err(ParamError::new("count", format!("{count}: too many modes for nmax = {nmax}")));
        }
        kc *= 1.15;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dissertation_counts() {
        let nu = 1.0 / 3.0;
        for ((nmax, count), (lo, hi)) in DISSERTATION_MODE_SETS.iter().zip([(30.4405, 30.4995), (50.6429, 50.6563)]) {
            let sel = select_modes(nu, *nmax, *count).unwrap();
            assert_eq!(sel.len(), *count);
            assert!(sel.iter().all(|m| m.n <= *nmax && m.family == Family::Cos));
            let top = sel.last().unwrap().x;
            let mut roots = cos_roots(nu, *nmax, hi + 0.5);
            roots.sort_by(|a, b| a.x.total_cmp(&b.x));
            let next = roots[*count].x;
            assert_eq!(roots[*count - 1].x, top);
            assert!((top - lo).abs() < 1e-4 && (next - hi).abs() < 1e-4, "window [{top}, {next})");
            // The cutoff form gives the same count anywhere in the window.
            assert_eq!(roots.iter().filter(|r| r.x <= 0.5 * (top + next)).count(), *count);
            assert_eq!(select_modes_cutoff(nu, *nmax, top).unwrap().len(), *count);
            // Parameter-free alternatives do not reproduce it.
            assert_ne!(roots.iter().filter(|r| r.x <= *nmax as f64).count(), *count);
        }
    }

    #[test]
    fn table_json_shape() {
        let t = mode_table(1.0 / 3.0, 3, 2).unwrap();
        assert_eq!(t.modes.len(), 4 * 3);
        let v: serde_json::Value = serde_json::to_value(&t).unwrap();
        let m = &v["modes"][0];
        assert!(v["nu"].is_number());
        for key in ["n", "l", "kR", "omega_R_over_c"] {
            assert!(m.get(key).is_some(), "{key}");
        }
        assert_eq!(m.as_object().unwrap().len(), 4);
        // n = 0, l = 0 is the lowest breathing mode.
        assert!((t.modes[0].kr - 2.0694).abs() < 1e-3);
        assert!(mode_table(1.5, 3, 2).is_err());
        assert!(mode_table(0.3, 1000, 2).is_err());
    }

    #[test]
    fn table_in_order_none_skipped() {
        let t = mode_table(0.25, 20, 15).unwrap();
        for n in 0..=20u32 {
            let xs: Vec<f64> = t.modes.iter().filter(|m| m.n == n).map(|m| m.kr).collect();
            assert_eq!(xs.len(), 16);
            assert!(xs.windows(2).all(|w| w[1] > w[0] + 1e-6), "n={n}");
            // Same as an independent scan with a 4× finer grid.
            let fine = roots_n(n, 0.25, xs[15] + 1e-9, 16, GRID_STEP / 4.0);
            for (a, b) in xs.iter().zip(&fine) {
                assert!((a - b.x).abs() < 1e-11);
            }
        }
    }
}
