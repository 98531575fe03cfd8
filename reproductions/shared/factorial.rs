//! Two-level factorial designs over the readings of the text, shared by `sens_ch4` and
//! `sens_ch5`: cells named by the factors they switch on, contrasts (main effects and two-factor
//! interactions), and the pairing of two cells' runs on the samples both completed.
//!
//! For a design of k factors with one value y per cell, the effect of a contrast (a factor's
//! sign, or the product of two factors' signs, ±1 per cell) is Σ c·y / 2^(k−1): for a main
//! effect, the mean over the cells with the factor minus the mean over those without (Box,
//! Hunter & Hunter, *Statistics for Experimenters*, 2nd ed., 2005, ch. 5).

use crate::harness::RunResult;
use std::collections::BTreeSet;

/// A factor: its letter and what it switches.
pub type Factor = (char, &'static str);

/// Every subset of the factors' letters, in standard order (the first factor fastest).
pub fn subsets(factors: &[Factor]) -> Vec<String> {
    (0..1u32 << factors.len())
        .map(|m| factors.iter().enumerate().filter(|(i, _)| m >> i & 1 == 1).map(|(_, (c, _))| *c).collect())
        .collect()
}

/// The name of the cell with the factors `on`: `lit` (the literal reading) for none, else `f`
/// and the letters (`fAC`).
pub fn cell_name(on: &str) -> String {
    if on.is_empty() {
        "lit".into()
    } else {
        format!("f{on}")
    }
}

/// What the cell with the factors `on` changes, in words.
pub fn describe(on: &str, factors: &[Factor]) -> String {
    if on.is_empty() {
        return "literal reading".into();
    }
    on.chars()
        .map(|c| factors.iter().find(|f| f.0 == c).map_or(String::new(), |f| format!("{c}: {}", f.1)))
        .collect::<Vec<_>>()
        .join(" + ")
}

/// The contrasts of the design: each main effect, then each two-factor interaction, as (key,
/// label): `A`, "main effect A (2⁴): …"; `AB`, "interaction A×B (2⁴)".
pub fn contrasts(factors: &[Factor]) -> Vec<(String, String)> {
    let design = match factors.len() {
        3 => "2³".to_string(),
        4 => "2⁴".to_string(),
        k => format!("2^{k}"),
    };
    let mut v: Vec<(String, String)> =
        factors.iter().map(|(c, w)| (c.to_string(), format!("main effect {c} ({design}): {w}"))).collect();
    for i in 0..factors.len() {
        for j in i + 1..factors.len() {
            let (a, b) = (factors[i].0, factors[j].0);
            v.push((format!("{a}{b}"), format!("interaction {a}×{b} ({design})")));
        }
    }
    v
}

/// The effect of contrast `key` over the cells `subsets` (all 2^k of them), with `y` the value of
/// a cell (by its factor letters); `None` if any cell has none.
pub fn effect(key: &str, subsets: &[String], y: impl Fn(&str) -> Option<f64>) -> Option<f64> {
    let mut sum = 0.0;
    for s in subsets {
        let sign: f64 = key.chars().map(|f| if s.contains(f) { 1.0 } else { -1.0 }).product();
        sum += sign * y(s)?;
    }
    Some(sum / (subsets.len() / 2).max(1) as f64)
}

/// The runs of cells `a` and `b` (as told by `is`) at the run keys (`key`: the coordinates that
/// pair two cells' runs, angle and sample) completed in both.
pub fn paired(
    runs: &[RunResult],
    is: impl Fn(&RunResult, &str) -> bool,
    key: impl Fn(&RunResult) -> (u64, u64),
    a: &str,
    b: &str,
) -> Vec<RunResult> {
    let done =
        |p: &str| -> BTreeSet<(u64, u64)> { runs.iter().filter(|r| is(r, p) && r.result.is_ok()).map(&key).collect() };
    let both: BTreeSet<(u64, u64)> = done(a).intersection(&done(b)).copied().collect();
    runs.iter().filter(|r| (is(r, a) || is(r, b)) && both.contains(&key(r))).cloned().collect()
}

/// Failed runs and the largest relative energy error among the runs `mine`.
pub fn tally(mine: &[&RunResult]) -> (usize, f64) {
    let failed = mine.iter().filter(|r| r.result.is_err()).count();
    (failed, mine.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max))
}

#[cfg(test)]
mod tests {
    use super::*;

    const F: [Factor; 3] = [('A', "a"), ('B', "b"), ('C', "c")];

    #[test]
    fn effects_of_an_additive_design_are_its_coefficients() {
        // y = 1 + 0.5 A + 0.2 B (A, B = ±1 half-effects): the main effect of A is 2 × 0.5, of B
        // 2 × 0.2, of C 0, and no interaction.
        let subsets = subsets(&F);
        assert_eq!(subsets.len(), 8);
        assert_eq!(subsets[0], "");
        assert_eq!(subsets[7], "ABC");
        let sign = |s: &str, c: char| if s.contains(c) { 1.0 } else { -1.0 };
        let y = |s: &str| Some(1.0 + 0.5 * sign(s, 'A') + 0.2 * sign(s, 'B'));
        let e = |k: &str| effect(k, &subsets, y).unwrap();
        assert!((e("A") - 1.0).abs() < 1e-12 && (e("B") - 0.4).abs() < 1e-12 && e("C").abs() < 1e-12);
        assert!(e("AB").abs() < 1e-12);
        let y2 = |s: &str| Some(sign(s, 'A') * sign(s, 'B'));
        assert!((effect("AB", &subsets, y2).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(effect("A", &subsets, |s: &str| (s != "C").then_some(1.0)), None);
        assert_eq!(contrasts(&F).len(), 6);
        assert_eq!(cell_name(""), "lit");
        assert_eq!(cell_name("AC"), "fAC");
        assert_eq!(describe("AC", &F), "A: a + C: c");
    }
}
