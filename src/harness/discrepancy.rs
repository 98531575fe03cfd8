//! Where the dissertation's equations and numbers do not fit together, and how we read
//! them. REPORT.md prints every entry of [`all`].
//!
//! The struct is `const`-constructible so that each part of the crate can keep its own
//! `pub const DISCREPANCIES: &[...]` beside the code it concerns: this module holds the
//! simulator's and the reproductions' ([`SIMULATOR`]); `theory` and `modal` export their
//! own lists, converted here (`From`, into [`Record`]) and appended in [`all`].

use serde::Serialize;

/// One discrepancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Discrepancy {
    /// Short stable slug (`eq1_11_sound_speed`).
    pub id: &'static str,
    /// Which part of the crate records it (`simulator`, `theory`, `modal`, a case id).
    pub origin: &'static str,
    /// Where in the dissertation ("Ch. 1.2, Eq. 1.11 vs Ch. 2.1.1").
    pub source: &'static str,
    /// What does not fit together.
    pub issue: &'static str,
    /// What we do about it (our reading, and where it is implemented).
    pub reading: &'static str,
    /// Case ids whose numbers depend on the reading (empty: none yet).
    pub affects: &'static [&'static str],
}

/// The simulator's and the reproductions' interpretations.
pub const SIMULATOR: &[Discrepancy] = &[
    Discrepancy {
        id: "random_lattice_ka_units",
        origin: "simulator",
        source: "Ch. 4.1 (k_a = 1.0, measured E = 9.54·10³), Ch. 5 (c is \"the one-dimensional velocity of sound\")",
        issue: "Read literally (k_a = 1 m c²/R² with bond length ℓ ≈ 0.044 R for 1600 points), the random lattice's \
                own sound speed is ℓ√(k_a/m) ≈ 0.04 c, every 0.1 c impact is supersonic and E is of order 1, not the \
                stated 9.54·10³; no reading that keeps 0.1 c subsonic gives E = 9.54·10³.",
        reading: "Spring constants given in m c²/R² are read in bond-length units, k = k_a m c²/ℓ² (k_b m c²/ℓ⁴), ℓ the \
                  mean natural bond length: k_a = 1 makes the one-dimensional sound speed of a chain of such bonds c \
                  (scene::StiffnessUnit::BondLength). Measured (fig4_03, 348-point band, 10 samples): E/k = 1.11 ± 0.03 under \
                  every protocol tried, i.e. E ≈ 390 m c²/R² in this reading; E = 9.54·10³ would need k ≈ 8.5·10³ m c²/R² \
                  (a band ~25× denser than the disk). ν = 0.25 ± 0.01 against the stated 0.075; no protocol tried \
                  (holds, gauges, aspect, sampling) gives ν below 0.19. Consequences in Ch. 4–5: the disk's \
                  wave speeds are ≈ c (shear ≈ 0.6 c), so Ch. 4's grazing impacts (v_t up to 0.6 c) approach the \
                  shear speed, and Ch. 5's soft wall (k_a/100) has a sound speed ≈ 0.1 c, the impact speed: its \
                  0.1 c impacts blow up by penetration (fig5_02, soft_runs_completing). The dissertation's E would \
                  make every scene ≈ 6–7× slower relative to its material. Tested in commit 74fcfb65 by running \
                  Ch. 4's scene at lower normal speeds (examples/ch4_speed_scan, 12 samples): the e plateau is 0.69 at \
                  0.1 c, 0.81 at 0.07 c (the text's 0.8), 0.90 at 0.05 c, but β on 2.5 ≤ cot γ ≤ 6.7 only rises \
                  from ≈ −0.1 to ≈ 0.1 (the text's β0 = 0.56): a speed factor ≈ 1.4 explains e, not β. Tested in \
                  commit 3737bce8 on Ch. 5's soft wall (examples/ch5_stiffness_probe, 4 lattices per angle, velocity \
                  Verlet at 10⁻³/√F R/c): with every spring constant ×F = 24.3 (E → 9.5·10³, the text's number) and \
                  the contact's FoldRule::Facing, every impact completes and mean e over Ψ₁ = 0.5, 1, 2, 3, 4.5, 6, \
                  8 is 0.66, 0.68, 0.80, 0.95, 1.01, 1.00, 0.99 (single impacts up to 1.24), μ is 0.17, 0.24, \
                  0.40, 0.34, 0.33, 0.33, 0.33: e rising to about 1 near Ψ₁ = 4.5–6 and a μ peak at small Ψ₁, as in \
                  Figs 5.2 and 5.4 (4-lattice noise: the full sweep's mean e stays below 1, below). At F = 1 the same scene sinks the disk 1.4–1.8 R into the 2 R wall (e ≈ 0.24, \
                  contact ≈ 140 R/c). Commit 4c437e73 scanned F on both chapters (2 lattices per point): Ch. 5's e \
                  at Ψ₁ = 0.5 and 4.5 is 0.28/0.21 at F = 2 (the disk sinks through the wall), 0.35/0.80 at F = 4, \
                  0.47/0.87 at F = 8, 0.66/1.03 at F = 24.3; Ch. 4's scene at F = 24.3 (12 lattices, \
                  examples/ch4_speed_scan … 24.3) gives e = 0.93, 0.91, 0.89, 0.88, 0.96, 0.95 at cot γ = 10, \
                  6.7, 4, 2.5, 1, 0.4 (the text's plateau is 0.8; ours at F = 1 is 0.70) and β ≈ −0.7 at \
                  cot γ ≥ 4 (the text's β0 = 0.56), and its grazing impacts (cot γ = 0.1) penetrate. No single \
                  factor serves both chapters: Ch. 4's e plateau asks for F ≈ 2, Ch. 5's e near 1 at large Ψ₁ for \
                  F ≳ 20 (at F = 24.3 the full sweep's mean e rises to 0.975 at Ψ₁ = 10 without exceeding 1, \
                  while single impacts reach 1.41; fig5_02). The Ch. 4 cases keep the bond-length reading; Figs 5.2, 5.4, 5.5 and 5.7 run in the stiff \
                  reading (F = 9.54·10³/392, `shared::ch5::Reading::Stiff`, at Δt = 10⁻³ R/c on the soft wall, \
                  economy `ch5_stiff_step`, and 10⁻³/√F on the hard wall), and fig5_02 keeps a bond-length probe that tests the failure. \
                  Once the surfaces follow the text (sens_ch4, the literal reading, 32 paired samples), the one units \
                  choice left open, the wall's stiffness in the disk's bond length (the wall's sound speed ≈ 7× the \
                  disk's) or in its own (E_w/E_d ≈ 2; factor D), moves e by +0.069 ± 0.013, beta0_plateau by −0.14 ± 0.06 and μ0 by −0.005 ± 0.003 (2⁴ main effects): it \
                  matters for e, not for β or μ, and together with the chain-topped wall (cell fAD) it brings e to \
                  0.830, inside the text's band. The Ch. 4 figures, on the literal reading since 2026-12-22, keep the \
                  disk's bond length for both bodies (the reading the words support, shared/ch4.rs item 7).",
        affects: &["fig4_03", "fig4_05", "fig4_06", "fig4_07", "fig5_02", "fig5_04", "fig5_05", "fig5_07"],
    },
    Discrepancy {
        id: "eq1_15_folded_surface",
        origin: "simulator",
        source: "Ch. 1.3 Eq 1.15 and Ch. 5.1 (\"l_s is the distance between each surface mass point of the disk and \
                 the nearest surface spring of the wall\")",
        issue: "The soft wall of Ch. 5 folds: under the rough hard disk its surface forms zero- or negative-width \
                fingers (turning angles of 179–180° between surface springs; 37 folded wall triangles 8 R/c into \
                the impact at Ψ₁ = 3, examples/ch5_penetration). Beside such a finger the nearest spring can be \
                the finger's far side, which turns its inner side to a disk point that is outside the wall: Eq 1.15 \
                then pulls the point into the fold, and the side test reports a penetration that never happened \
                (the point's signed distance was −0.042 R for the 40 steps before the stop, with no crossing).",
        reading: "Eq 1.15 as printed is the default everywhere (forces::FoldRule::Nearest): every case runs with it, \
                  and fig5_02's soft-wall probe still stops with Fault::Penetration. FoldRule::Facing is the \
                  alternative for folding walls: a point on the inner side of its nearest spring is a penetration \
                  only if the winding number of the wall outline says it is inside the wall \
                  (forces::surface::inside_chain); beside a fold the force comes from the nearest spring that faces \
                  it or the nearest chain vertex (a central force), which keeps the potential continuous. Where the \
                  printed rule does not fault the two rules give bit-identical forces (property test). With Facing \
                  and the crate's stiffness reading the soft-wall impacts at 0.1 c complete only at small Ψ₁ \
                  (0.5, 1), with the disk sunk 1.4–1.8 R into the 2 R wall and e ≈ 0.24; at Ψ₁ = 3 and 6 a disk \
                  point does get inside the wall (at Ψ₁ = 3 after sliding 7 R, to the wall's fixed end). With the \
                  stiffer reading every impact tried completes (random_lattice_ka_units).",
        affects: &["fig5_02", "fig5_04", "fig5_07"],
    },
    Discrepancy {
        id: "ch3_time_step",
        origin: "fig3_02",
        source: "Ch. 3.2 (\"the fourth order symplectic numerical method with the time step Δt = 10⁻² R/c\")",
        issue: "At Δt = 10⁻² R/c (also 5·10⁻³ and 3·10⁻³) the disk moves several decay lengths 1/a0 of the contact \
                force per step (a0 = 100/d0 = 2000/R) and a disk point passes through a wall surface spring within \
                ≈ 70 steps: the run blows up.",
        reading: "The step is read as 10⁻² √(m/κ) = 5·10⁻⁴ R/c, the unit in which Ch. 2.1.3 states model A's steps; \
                  stable and converged (e at 0.18 c: 0.25562, 0.25539, 0.25485 at Δt = 2·10⁻³, 10⁻³, 2.5·10⁻⁴ R/c). \
                  Full fidelity uses it, quick 2·10⁻³ R/c.",
        affects: &["fig3_02"],
    },
    Discrepancy {
        id: "ch3_wall_poisson_free",
        origin: "fig3_02",
        source: "Ch. 3.2 (\"We set k1 and k2 as Young's modulus of the elastic wall is equal to that of the elastic \
                 disk\"), App. C",
        issue: "One condition for two spring constants: E_wall = E_disk leaves the wall's Poisson ratio free, and it \
                matters: at D_d/T_w = 1, 0.1 c, e = 0.074 … 0.333 for ν = 0.1 … 0.45.",
        reading: "ν = 1/3, i.e. k1 = 2 k2, the one isotropic square lattice: the wall is then the disk's material (same E \
                  and ν in every direction).",
        affects: &["fig3_02"],
    },
    Discrepancy {
        id: "ch3_wall_density",
        origin: "fig3_02",
        source: "Ch. 3.2 (the wall's density is not given)",
        issue: "A mass m per point at spacing d0 makes the square wall √3/2 as dense as the triangular disk; e then drops \
                by 15 % (0.243 against 0.288 at D_d/T_w = 1, 0.1 c).",
        reading: "The wall's point mass is chosen so that its density equals the disk's (the wall as the disk's material).",
        affects: &["fig3_02"],
    },
    Discrepancy {
        id: "ch4_delta_typo",
        origin: "fig4_06",
        source: "Ch. 4.4 (\"When δ takes 3.0 × 10⁻³R, β approaches the stable maximum value β0 = 0.56\") vs Ch. 1.3 and the same paragraph",
        issue: "The sentence that gives β0 = 0.56 prints δ = 3.0 × 10⁻³ R. The same paragraph runs δ = 2.15 × 10⁻² R → \
                this value → \"for larger δ\", and pairs μ0 = 0.18 with δ = 3.0 × 10⁻² R; Ch. 1.3 says \"In most of our \
                simulation … δ = 3 × 10⁻² R\", and Ch. 4.3's β0 = 0.56, μ0 = 0.18 print no δ of their own.",
        reading: "A typo for 3.0 × 10⁻² R: β0 = 0.56 and μ0 = 0.18 are read at δ = 0.03 R (`reproductions/shared/ch4.rs`, DELTA).",
        affects: &["fig4_06", "fig4_07"],
    },
    Discrepancy {
        id: "ch4_5_unstated_choices",
        origin: "simulator",
        source: "Ch. 1.3, 4.1–4.4, 5.1 (quoted item by item in reproductions/shared/ch4.rs and ch5.rs, \"Readings of the text\")",
        issue: "The surfaces the disk and the wall present to each other rest on choices the text does not make in so \
                many words: (1) the wall's surface and sides (\"x_i and y_i are uniform random numbers\"; \"fixed \
                boundary condition for both side ends\"); (2) the disk's boundary (\"we connect all mass points … \
                using the Delaunay triangulation\"); (3) the roughness draw (\"normal random numbers whose average value \
                is 0 … make the initial position of particles on surfaces of both the disk and the wall deviate with \
                them\"); (4) the sampling (\"r_i and θ_i are uniform random numbers\"); (5) the end of a run (t_f, \
                \"time when restitution period terminates\"); (6) the ensemble (\"100 samples of disk … by using 100 sets \
                of normal random numbers\"); (7) the units (\"k_a = 1.0 × mc²/R²\" with c \"the one-dimensional \
                velocity of sound\"); (8) the force beyond a spring's end (\"n^s is the normal unit vector to the \
                spring\"); (9) the β0 estimator (\"β approaches the stable maximum value β0\"; \"broken lines are \
                Eq.(4.3)\").",
        reading: "Written down before the runs that test them (2026-12-21). Literal reading of Ch. 4 \
                  (scene::presets::SurfaceReading::literal_ch4): (1) random points only, the hull's top as the surface \
                  (random_rect.surface = hull); (2) no boundary ring, no sliver filter (DiskOptions::LITERAL); (3) plain \
                  Gaussian, isotropic, never redrawn (roughness_draw = plain); (4) polar sampling; (5) the first end of \
                  contact, as now; (6) fixed lattices, the disk's roughness redrawn per sample (roughness_seed); (7) the \
                  disk's bond length for both bodies, as now; (8) along the spring's normal everywhere (ends = normal); \
                  (9) both `beta0` (Walton fit) and `beta0_plateau` (mean over cot γ ≥ 2.5), and μ0 from the slope on \
                  0 ≤ cot γ ≤ 2. Ch. 5 reads (4) as uniform by area (\"with the same density\") and (6) as everything \
                  redrawn (\"100 samples in random numbers\"). Since 2026-12-22 the entries of Figs 4.5–4.7 and 5.2–5.7 \
                  judge the literal reading; every earlier run used SurfaceReading::PRESENT (populated wall chain, ring \
                  and sliver filter, redrawn draws, uniform sampling, all redrawn, central force at the ends), kept as \
                  each figure's variant `present` (values <name>_present). Measured by the case sens_ch4 (`restitution run sens_ch4 --full`: 2⁴ factorial of the \
                  chain wall with vertex ends A, ring + sliver filter B, redrawn roughness C, the wall in its own \
                  bond length D, plus choices 1, 4, 6, 8 alone and the present reading; 32 paired samples × 8 angles, \
                  5 fixed lattices; se from the bootstrap over samples): the literal reading gives e = 0.702 ± 0.017, \
                  beta0_plateau = −0.38 ± 0.28, μ0 (sliding slope) = 0.015 ± 0.007 against the text's 0.8, 0.56, 0.18. \
                  The wall's surface carries the friction: A's main effect on μ0 is +0.112 ± 0.005 (alone +0.121 ± \
                  0.009, to 0.136), no other choice moves μ0 by more than 0.013; on e, A +0.118 ± 0.010 and D +0.069 \
                  ± 0.013 (A and D together: e = 0.830), uniform sampling −0.100 ± 0.020 and the ring −0.086 ± \
                  0.020 alone; on beta0_plateau, A +0.72 ± 0.14 with an A×B interaction +0.35 ± 0.13, the best cell \
                  +0.30 ± 0.3. The vertex fallback (8) changes nothing on the hull wall (its facets' ends are never \
                  reached: Δ = 0 exactly). The literal reading's mean β rises monotonically from −0.97 (cot γ = 0.25) \
                  to −0.04 ± 0.51 (cot γ = 10) with no plateau; Walton's fit of Eq 4.3 leaves β0 undetermined (singular) \
                  in 4 of 21 cells (fC, fBC, fD, fBD), whose means stay near −1 or still rise at cot γ = 10. At the \
                  dissertation's 100 samples × 14 angles (the literal series of fig4_05/fig4_06, 1400 impacts, none \
                  failed) the literal reading gives e_plateau 0.682, beta0_plateau −0.86, beta0_fit −0.74, μ0 0.005. \
                  (5) The end of a run does not matter: continued until 10 R/c pass without contact \
                  (stop.until_quiet), 17 % of the literal reading's impacts and 31 % of the present reading's touch \
                  the wall again, with 1.5·10⁻⁴ and 6.4·10⁻⁴ of the first contact's normal impulse on average \
                  (largest 3.5·10⁻²), and e, β0, μ0 move by at most 0.002. Size (case size_ch4, the disk's and the \
                  wall's point counts 1600/6400 crossed at l_th fixed, present reading, 16 paired samples): the wall \
                  carries the rise of β with the point count (main effect of the wall on beta0_plateau +0.41, on \
                  beta0_fit +0.36, on μ0 +0.068; of the disk −0.26, −0.14, −0.024), and the flattening the text \
                  attributes to the disk is not resolved (disk effect on the large-cot spread −0.07 ± 0.14). sens_ch5 \
                  (2³ of A, B, C on the soft and hard walls, Ψ₁ = 1 … 10, 8 samples): the literal reading's largest \
                  mean e is 0.91 ± 0.08 (soft) and 0.99 ± 0.08 (hard), both inconclusive against e > 1; the chain wall \
                  with vertex ends (A) carries e > 1 on the hard wall (main effect on e_max +0.90, on the mean e at \
                  Ψ₁ ≥ 4.5 +0.44) and moves the soft wall's by +0.06. At the dissertation's 100 samples × 12 Ψ₁ the \
                  literal soft-wall sweep (fig5_02, 1200 impacts, none failed) rises monotonically from 0.62 (Ψ₁ = \
                  0.25) to 0.915 ± 0.026 (Ψ₁ = 10), no peak and no e > 1, with μ falling from 0.064 to 0.013 \
                  (fig5_04); the literal hard-wall sweep (fig5_05, 1200 impacts, none failed) stays almost constant, \
                  0.89 … 0.971 ± 0.020, never reaching 1 (μ ≈ 0.01). The literal wall is the convex hull's top, a few \
                  long facets on which the rough disk barely grips: in Ch. 4 its β stays near −1 (fig4_06: β0 fit \
                  −0.74 ± 0.23, beta0_plateau −0.86 ± 0.15, μ0 0.004) and e does not fall at grazing incidence \
                  (fig4_05: 0.68–0.72 at every angle).",
        affects: &["fig4_05", "fig4_06", "fig4_07", "fig5_02", "fig5_04", "fig5_05", "fig5_07"],
    },
    Discrepancy {
        id: "fig1_2_spring_count",
        origin: "simulator",
        source: "Ch. 1.3 (\"we connect all mass points with nonlinear springs using the Delaunay triangulation\"; \
                 \"1099 mass points and 3153 springs\", Fig. 1.2)",
        issue: "A full Delaunay triangulation of V points with h on the hull has 3V − 3 − h edges: 3153 springs on 1099 \
                points need h = 141 hull points. Random points in a disk, as the text builds them, give 20–40 hull \
                points (≈ 3265 springs); the printed count fits a populated boundary or a triangulation with ≈ 110 \
                boundary edges removed, which the text does not describe.",
        reading: "The literal reading follows the words (random points only, every point connected: `DiskOptions::LITERAL`); \
                  the crate's default boundary ring (round(2√(πn)) points on the circle, 118 hull points and 3176 \
                  springs at 1099 points) and sliver filter are kept as a named variant (`lattice::random`). Which \
                  surface the runs use is stated per case (`reproductions/shared/ch4.rs`, readings).",
        affects: &["fig4_05", "fig4_06", "fig4_07"],
    },
    Discrepancy {
        id: "ch4_point_density",
        origin: "simulator",
        source: "Ch. 4.1 (\"1600 for both the disk and the wall\", wall 8R × 2R), Ch. 4.4 (\"When the number of mass \
                 points is larger than 1600, all the mass points in the rectangle cannot be connected by the Delaunay \
                 triangulation\"), Ch. 5.1 (800 + 4000 points \"with the same density\"), Ch. 1.3 (polar sampling)",
        issue: "Ch. 4's 1600 points in πR² and in 16R² make the wall 16/π ≈ 5× sparser than the disk, where Ch. 5 \
                insists on the same density; Ch. 4.4 says more than 1600 points cannot be triangulated while Ch. 5 \
                triangulates a 4000-point wall. §1.3's polar recipe (r uniform) gives a density ∝ 1/r, which is not \
                \"the same density\" as a uniform rectangle, while App. B's k̂_r = R/√2 and 1 + mR²/I = 3 are a \
                uniform disk's.",
        reading: "Each chapter is read on its own words: Ch. 4 with 1600 + 1600 points and §1.3's polar sampling as its \
                  literal reading (uniform by area as the variant); Ch. 5 with 800 + 4000 points uniform by area. The \
                  6400-point runs of fig4_06 go beyond Ch. 4.4's stated limit, as a test of the size trend.",
        affects: &["fig4_05", "fig4_06", "fig4_07", "fig5_02", "fig5_04", "fig5_05", "fig5_07"],
    },
    Discrepancy {
        id: "fig5_05_caption",
        origin: "fig5_05",
        source: "Ch. 5.4, Fig. 5.5 caption (\"The relation between Ψ1 and μ in the case of hard wall\") vs its text",
        issue: "The caption says the figure plots μ; the text citing it says \"e takes almost constant value to \
                exceed unity abruptly around Ψ1 = 4.5 (Fig. 5.5)\".",
        reading: "The case follows the text (e against Ψ1 on the hard wall); μ is kept as a series in the tables.",
        affects: &["fig5_05"],
    },
    Discrepancy {
        id: "eq1_11_sound_speed",
        origin: "simulator",
        source: "Ch. 1.2 after Eq. 1.11 (c = √(E*/ρ), E* = E/(1 − ν²)) vs Ch. 2.2.1, Fig. 2.2 (c = √(E/ρ))",
        issue: "Eq. 1.11 is written with c = √(E*/ρ), while Ch. 2 measures speeds in c = √(E/ρ); with ν = 1/3 the two \
                differ by √(9/8) ≈ 1.061, which moves the predicted contact time by about 6 % (and the argument of \
                the logarithm by the same factor).",
        reading: "Speeds and times are in c = √(E/ρ) (model A: c² = κ d0²/m). Fig 2.5's prefactor is fitted in those \
                  units; with c* = √(E*/ρ) the fitted prefactor would be about 6 % larger. The report shows both.",
        affects: &["fig2_05"],
    },
    Discrepancy {
        id: "fig2_05_radius_unit",
        origin: "fig2_05",
        source: "Ch. 2.2.1, Fig. 2.5 caption (\"R = 40, 60, 70 and 80 correspond to the number of mass points 5815, \
                 13057, 17761 and 23233\")",
        issue: "Elsewhere lengths are in R (R = 1); in Fig. 2.5 R is the radius in lattice constants d0. The \
                abscissa values (impact speeds) of Fig. 2.5 are not in the text, and neither is the contact time's \
                definition (the potential wall of Eq. 2.1 never quite lets go).",
        reading: "R/d0 = 40, 60, 70, 80 (point counts checked against the caption in the case). Contact = wall force \
                  above 10⁻³ of its peak (measure::DEFAULT_CONTACT_THRESHOLD); speeds span the range of Fig. 2.2 \
                  below the plastic threshold (v ≤ 0.2 c, Ch. 2.2.1).",
        affects: &["fig2_05"],
    },
    Discrepancy {
        id: "model_a_time_step",
        origin: "simulator",
        source: "Ch. 2.1.3 (RK4 with Δt = 1.6·10⁻³ √(m/κ); \"checked by the fourth order symplectic integral method \
                 with Δt = 5.0·10⁻³ √(m/κ)\")",
        issue: "Not a contradiction: two schemes are named for model A. Per unit of simulated time RK4 at its step costs \
                (4/1.6)/(3/5) ≈ 4.2 times Forest–Ruth at its step (force evaluations per step / step).",
        reading: "Reproductions of model A use Forest–Ruth at Δt = 5·10⁻³ √(m/κ), and each checks on one run that the \
                  preset RK4-step value (scene::presets::model_a_dt) gives the same result.",
        affects: &["fig2_05"],
    },
];

/// One entry of [`all`]: a [`Discrepancy`], or one of `theory`'s or `modal`'s converted
/// (their records name the equation, what is printed and what is implemented; here they
/// get an id, an origin and the same five fields as the simulator's).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Record {
    /// Short stable slug, unique over [`all`] (`eq1_11_sound_speed`, `theory_eq1_3`).
    pub id: String,
    /// Which part of the crate records it (`simulator`, `theory`, `modal`, a case id).
    pub origin: String,
    /// Where in the dissertation.
    pub source: String,
    /// What does not fit together.
    pub issue: String,
    /// What we do about it.
    pub reading: String,
    /// Case ids whose numbers depend on the reading (empty: none yet).
    pub affects: Vec<&'static str>,
}

impl From<&Discrepancy> for Record {
    fn from(d: &Discrepancy) -> Self {
        Self {
            id: d.id.into(),
            origin: d.origin.into(),
            source: d.source.into(),
            issue: d.issue.into(),
            reading: d.reading.into(),
            affects: d.affects.to_vec(),
        }
    }
}

/// `eq` + the equation label in lower-case ASCII, runs of anything else as one `_`
/// ("4.5 / B.23 (signs)" → `eq4_5_b_23_signs`).
fn slug(equation: &str) -> String {
    let mut out = String::from("eq");
    let mut gap = false;
    for ch in equation.chars() {
        if ch.is_ascii_alphanumeric() {
            if gap && out.len() > 2 {
                out.push('_');
            }
            out.push(ch.to_ascii_lowercase());
            gap = false;
        } else {
            gap = true;
        }
    }
    out
}

/// "Eq. 1.3" for an equation number (digits, or an appendix letter and a dot), the label
/// itself otherwise ("text before 5.9").
fn equation_source(equation: &str) -> String {
    let b = equation.as_bytes();
    let numbered =
        b.first().is_some_and(u8::is_ascii_digit) || (b.len() > 1 && b[0].is_ascii_uppercase() && b[1] == b'.');
    if numbered {
        format!("Eq. {equation}")
    } else {
        equation.to_string()
    }
}

fn printed_equation(origin: &str, equation: &str, printed: &str, corrected: &str, reason: &str) -> Record {
    Record {
        id: format!("{origin}_{}", slug(equation)),
        origin: origin.into(),
        source: equation_source(equation),
        issue: format!("Printed: {printed}."),
        reading: format!("Implemented: {corrected}. {reason}"),
        affects: Vec::new(),
    }
}

/// A record from a module's list of printed-equation corrections (theory and modal share
/// [`crate::theory::Discrepancy`]); `origin` prefixes the id.
fn from_printed(origin: &'static str, d: &crate::theory::Discrepancy) -> Record {
    printed_equation(origin, d.equation, d.printed, d.corrected, d.reason)
}

/// Every registered discrepancy: the simulator's ([`SIMULATOR`]), then
/// [`crate::theory::DISCREPANCIES`], then [`crate::modal::DISCREPANCIES`].
pub fn all() -> Vec<Record> {
    SIMULATOR
        .iter()
        .map(Record::from)
        .chain(crate::theory::DISCREPANCIES.iter().map(|d| from_printed("theory", d)))
        .chain(crate::modal::DISCREPANCIES.iter().map(|d| from_printed("modal", d)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_part_with_unique_ids() {
        let a = all();
        assert_eq!(a.len(), SIMULATOR.len() + crate::theory::DISCREPANCIES.len() + crate::modal::DISCREPANCIES.len());
        let mut ids: Vec<&str> = a.iter().map(|r| r.id.as_str()).collect();
        ids.sort_unstable();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n, "duplicate discrepancy ids");
        for origin in ["simulator", "theory", "modal"] {
            assert!(a.iter().any(|r| r.origin == origin), "no {origin} entries");
        }
        assert!(a.iter().all(|r| !r.source.is_empty() && !r.issue.is_empty() && !r.reading.is_empty()));
    }

    #[test]
    fn slugs_and_sources() {
        assert_eq!(slug("4.5 / B.23 (signs)"), "eq4_5_b_23_signs");
        assert_eq!(slug("2.4 (u_φ)"), "eq2_4_u");
        assert_eq!(equation_source("D.13 (first line)"), "Eq. D.13 (first line)");
        assert_eq!(equation_source("1.6 (also 1.8, 1.9)"), "Eq. 1.6 (also 1.8, 1.9)");
        assert_eq!(equation_source("text before 5.9"), "text before 5.9");
    }
}
