//! The reproductions: one module per figure of the dissertation, each a [`Reproduction`]
//! with its reference data in `reference-data/<id>.json`.
//!
//! To add one: write `reproductions/figC_NN.rs` (see `fig2_05.rs`), add it to `mod` and to
//! [`all`] below, write `reference-data/figC_NN.json`, add `case!(figC_NN)` to
//! `tests/reproductions.rs`. The guard test fails if any of the three is missing.

pub mod ext3d_experiment;
pub mod ext3d_modes;
pub mod ext3d_normal;
pub mod ext3d_oblique;
pub mod fig2_02;
pub mod fig2_03;
pub mod fig2_04;
pub mod fig2_05;
pub mod fig2_06;
pub mod fig2_07;
pub mod fig2_08;
pub mod fig2_09;
pub mod fig2_10;
pub mod fig3_02;
pub mod fig4_03;
pub mod fig4_05;
pub mod fig4_06;
pub mod fig4_07;
pub mod fig5_02;
pub mod fig5_04;
pub mod fig5_05;
pub mod fig5_06;
pub mod fig5_07;
pub mod fig6_01;
pub mod fig6_02;
pub mod fig6_03;
pub mod sens_ch4;
pub mod sens_ch5;
mod shared;
pub mod size_ch4;
/// Every measured economy (`shared/economies.rs`), for REPORT.md.
pub use shared::economies::ECONOMIES;
pub mod stability_dt;
pub mod wp_model_a;
pub mod wp_model_b;
pub mod wp_oblique;
pub mod wp_resolution;

use crate::harness::{normalize_id, HarnessError, Reproduction};

/// Every case: the figures in figure order, the three-dimensional extensions, the sensitivity
/// studies, then the studies of speed and accuracy.
pub fn all() -> Vec<&'static dyn Reproduction> {
    vec![
        &fig2_02::Case,
        &fig2_03::Case,
        &fig2_04::Case,
        &fig2_05::Case,
        &fig2_06::Case,
        &fig2_07::Case,
        &fig2_08::Case,
        &fig2_09::Case,
        &fig2_10::Case,
        &fig3_02::Case,
        &fig4_03::Case,
        &fig4_05::Case,
        &fig4_06::Case,
        &fig4_07::Case,
        &fig5_02::Case,
        &fig5_04::Case,
        &fig5_05::Case,
        &fig5_06::Case,
        &fig5_07::Case,
        &fig6_01::Case,
        &fig6_02::Case,
        &fig6_03::Case,
        &ext3d_modes::Case,
        &ext3d_normal::Case,
        &ext3d_oblique::Case,
        &ext3d_experiment::Case,
        &sens_ch4::Case,
        &sens_ch5::Case,
        &size_ch4::Case,
        &stability_dt::Case,
        &wp_model_a::Case,
        &wp_model_b::Case,
        &wp_oblique::Case,
        &wp_resolution::Case,
    ]
}

/// The case with id `id` (`fig2.5`, `fig2_05`, ...).
pub fn find(id: &str) -> Result<&'static dyn Reproduction, HarnessError> {
    let norm = normalize_id(id).ok_or_else(|| HarnessError::UnknownCase(id.into()))?;
    all().into_iter().find(|c| c.id() == norm).ok_or(HarnessError::UnknownCase(id.into()))
}

/// The cases whose full-fidelity cache is committed under `results/` (every run made by the
/// current simulator or an equivalent one): `cargo test --release` re-reduces each of them from
/// the cache, with no simulation, and checks every value and verdict against its committed
/// full-tier snapshot (`tests/full_tier.rs`). A new case or reading joins this list once its
/// full cache is complete. `wp_model_a` and `wp_model_b` run the same plan at both fidelities,
/// so their quick test is their full one.
pub const FULL_TIER_COMMITTED: &[&str] = &[
    "fig2_02",
    "fig2_03",
    "fig2_04",
    "fig2_05",
    "fig2_06",
    "fig2_07",
    "fig2_08",
    "fig2_09",
    "fig2_10",
    "fig3_02",
    "fig4_03",
    "fig4_05",
    "fig4_06",
    "fig4_07",
    "fig5_02",
    "fig5_04",
    "fig5_05",
    "fig5_06",
    "fig5_07",
    "fig6_01",
    "fig6_02",
    "fig6_03",
    "ext3d_modes",
    "ext3d_normal",
    "ext3d_oblique",
    "ext3d_experiment",
    "sens_ch4",
    "sens_ch5",
    "size_ch4",
    "stability_dt",
    "wp_oblique",
    "wp_resolution",
];
