//! Economies: where a case models less than the dissertation's full model (a cheaper
//! integrator or step, a smaller wall, a static solve instead of damped dynamics) and what that
//! was measured to cost in the answer (a scene is modelled no bigger than its bands need).
//!
//! Like [`super::discrepancy`], the records are `const` so that they sit in one list beside
//! the code that uses them (`reproductions::ECONOMIES`); REPORT.md prints them as a table.
//! Each record names the measurement (a command or a case entry) so that it can be rerun: the
//! figures here are what that measurement printed, not targets.

use serde::Serialize;

/// Whether a measured economy is in use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum EconomyStatus {
    /// The cases listed use it.
    Adopted,
    /// Measured, not (yet) used: the reason is in `change` or `evidence`.
    Measured,
    /// Measured and rejected: the change in the answer exceeds the band.
    Rejected,
}

impl std::fmt::Display for EconomyStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            EconomyStatus::Adopted => "adopted",
            EconomyStatus::Measured => "measured, not adopted",
            EconomyStatus::Rejected => "rejected",
        })
    }
}

/// One economy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Economy {
    /// Short stable slug (`ch4_velocity_verlet`).
    pub id: &'static str,
    /// The cases it concerns.
    pub cases: &'static [&'static str],
    /// What is modelled instead.
    pub instead: &'static str,
    /// Of what (the dissertation's or the full model).
    pub of: &'static str,
    /// Time saved, as measured (a factor or seconds).
    pub saves: &'static str,
    /// The change in the answer, as measured, against the band it must stay under.
    pub change: &'static str,
    /// How it was measured (a command, a case entry).
    pub evidence: &'static str,
    /// Whether it is in use.
    pub status: EconomyStatus,
}

/// Checks a list: unique, non-empty ids and every text field filled.
pub fn validate(list: &[Economy]) -> Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for e in list {
        if e.id.is_empty() || !seen.insert(e.id) {
            return Err(format!("economy id `{}` is empty or repeated", e.id));
        }
        for (field, v) in
            [("instead", e.instead), ("of", e.of), ("saves", e.saves), ("change", e.change), ("evidence", e.evidence)]
        {
            if v.trim().is_empty() {
                return Err(format!("economy `{}`: field `{field}` is empty", e.id));
            }
        }
        if e.cases.is_empty() {
            return Err(format!("economy `{}`: field `cases` is empty", e.id));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: Economy = Economy {
        id: "x",
        cases: &["fig4_05"],
        instead: "a",
        of: "b",
        saves: "2×",
        change: "0",
        evidence: "cmd",
        status: EconomyStatus::Adopted,
    };

    #[test]
    fn validate_names_the_bad_field() {
        assert!(validate(&[E]).is_ok());
        assert!(validate(&[E, E]).unwrap_err().contains("repeated"));
        let blank = Economy { saves: " ", ..E };
        assert!(validate(&[blank]).unwrap_err().contains("`saves`"));
        let none = Economy { cases: &[], ..E };
        assert!(validate(&[none]).unwrap_err().contains("`cases`"));
    }
}
