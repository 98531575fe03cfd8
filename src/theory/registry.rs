//! Name → curve registry behind `restitution theory <name> …`.

use serde::Serialize;

use super::{
    check_e, check_mu, check_nu, hertz2d, hertz3d, hertz_friction, louge_tilt, maw, plastic, quasistatic,
    square_lattice, walton,
};
use crate::error::ParamError;

/// The curve's argument (the x axis).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArgumentInfo {
    /// Name, e.g. "cot_gamma".
    pub name: &'static str,
    /// Unit, e.g. "1" or "c".
    pub unit: &'static str,
}

/// One parameter of a curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParamInfo {
    /// Name as given on the command line (`--name value`).
    pub name: &'static str,
    /// Default value (the dissertation's where it gives one).
    pub default: f64,
    /// Unit.
    pub unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// A curve that [`evaluate`] can compute.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CurveInfo {
    /// Registry name.
    pub name: &'static str,
    /// One line: the theory and its equation numbers.
    pub description: &'static str,
    /// The argument.
    pub argument: ArgumentInfo,
    /// The parameters with defaults.
    pub params: Vec<ParamInfo>,
}

/// A computed curve: y(x), and for piecewise theories the regime of each point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Arguments, as given.
    pub x: Vec<f64>,
    /// Values.
    pub y: Vec<f64>,
    /// Regime per point (Walton: "sliding"/"sticking"; Maw: "i"/"ii"/"iii"), else None.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub regime: Option<Vec<String>>,
}

struct P<'a>(&'a [(&'static str, f64)]);

impl P<'_> {
    fn get(&self, name: &str) -> f64 {
        self.0.iter().find(|(n, _)| *n == name).map(|(_, v)| *v).expect("registry parameter resolved")
    }
}

type Eval = fn(&P, &[f64]) -> Result<Curve, ParamError>;

struct Spec {
    name: &'static str,
    description: &'static str,
    arg: (&'static str, &'static str),
    params: &'static [(&'static str, f64, &'static str, &'static str)],
    eval: Eval,
}

fn pointwise(xs: &[f64], f: impl Fn(f64) -> Result<f64, ParamError>) -> Result<Curve, ParamError> {
    let y = xs.iter().map(|&x| f(x)).collect::<Result<Vec<_>, _>>()?;
    Ok(Curve { x: xs.to_vec(), y, regime: None })
}

const E_RL: f64 = 9.54e3;

static SPECS: &[Spec] = &[
    Spec {
        name: "hertz2d_h",
        description: "2D Hertz, Eq 1.7: approach h(F) of a disk",
        arg: ("F", "m c²/R"),
        params: &[
            ("E", E_RL, "m c²/R²", "Young's modulus"),
            ("nu", 0.075, "1", "Poisson's ratio"),
            ("R", 1.0, "R", "disk radius"),
        ],
        eval: |p, xs| pointwise(xs, |f| hertz2d::indentation_eq1_7(f, p.get("E"), p.get("nu"), p.get("R"))),
    },
    Spec {
        name: "hertz2d_force",
        description: "2D Hertz, Eq 1.7 inverted by Brent: force F(h)",
        arg: ("h", "R"),
        params: &[
            ("E", E_RL, "m c²/R²", "Young's modulus"),
            ("nu", 0.075, "1", "Poisson's ratio"),
            ("R", 1.0, "R", "disk radius"),
        ],
        eval: |p, xs| pointwise(xs, |h| hertz2d::force_eq1_7(h, p.get("E"), p.get("nu"), p.get("R"))),
    },
    Spec {
        name: "hertz2d_xi_b",
        description: "2D Hertz with fit factor b, Eq 6.1 (bracket corrected): deformation ξ(P)",
        arg: ("P", "m c²/R"),
        params: &[
            ("E", E_RL, "m c²/R²", "Young's modulus"),
            ("R", 1.0, "R", "disk radius"),
            ("b", 1.55, "1", "factor b (theory 1 − ν²; Fig 6.2 fit 1.55)"),
        ],
        eval: |p, xs| pointwise(xs, |x| hertz2d::deformation_eq6_1(x, p.get("E"), p.get("R"), p.get("b"))),
    },
    Spec {
        name: "hertz3d_h",
        description: "3D Hertz, Eq 1.3 (exponent corrected): approach h(F) of two spheres",
        arg: ("F", "force"),
        params: &[
            ("E1", 1.0, "pressure", "Young's modulus of sphere 1"),
            ("nu1", 0.3, "1", "Poisson's ratio of sphere 1"),
            ("E2", 1.0, "pressure", "Young's modulus of sphere 2"),
            ("nu2", 0.3, "1", "Poisson's ratio of sphere 2"),
            ("R1", 1.0, "length", "radius of sphere 1"),
            ("R2", 1.0, "length", "radius of sphere 2"),
        ],
        eval: |p, xs| {
            let d = hertz3d::d_constant(p.get("E1"), p.get("nu1"), p.get("E2"), p.get("nu2"))?;
            pointwise(xs, |f| hertz3d::indentation_eq1_3(f, d, p.get("R1"), p.get("R2")))
        },
    },
    Spec {
        name: "hertz3d_contact_time",
        description: "3D Hertz, Eq 1.6: elastic contact time t_c(v) = 2.943 h*/v",
        arg: ("v", "speed"),
        params: &[("m_eff", 1.0, "mass", "reduced mass"), ("kappa_c", 1.0, "force/length^(3/2)", "κ_c of Eq 1.6")],
        eval: |p, xs| pointwise(xs, |v| hertz3d::contact_time_eq1_6(v, p.get("m_eff"), p.get("kappa_c"))),
    },
    Spec {
        name: "contact_time_2d",
        description: "2D quasi-static contact time, Eq 1.11: t_f(v) = (πR/c)√ln(4c/v)",
        arg: ("v", "c"),
        params: &[("R", 1.0, "R", "disk radius"), ("c", 1.0, "c", "sound speed √(E*/ρ)")],
        eval: |p, xs| pointwise(xs, |v| quasistatic::contact_time_eq1_11(v, p.get("R"), p.get("c"))),
    },
    Spec {
        name: "cor_eq1_12",
        description: "2D quasi-static COR, Eq 1.12: e(v)",
        arg: ("v", "c"),
        params: &[
            ("tau0", 0.01, "R/c", "dissipation time τ0"),
            ("E_star", 1.0, "m c²/R²", "effective modulus E*"),
            ("rho", 1.0, "m/R²", "density"),
            ("R", 1.0, "R", "disk radius"),
            ("c", 1.0, "c", "sound speed"),
        ],
        eval: |p, xs| {
            pointwise(xs, |v| {
                quasistatic::cor_eq1_12(v, p.get("c"), p.get("tau0"), p.get("E_star"), p.get("rho"), p.get("R"))
            })
        },
    },
    Spec {
        name: "cor_eq6_3",
        description: "2D quasi-static COR fitting form, Eq 6.3: e(v) = d1 √(1 − d2/√ln(4c/v))",
        arg: ("v", "c"),
        params: &[
            ("d1", 1.24, "1", "prefactor (theory 1; Fig 6.3 fit 1.24)"),
            ("d2", 1.08, "1", "2πτ0E*/(ρRc) (Fig 6.3 fit 1.08)"),
            ("c", 1.0, "c", "sound speed"),
        ],
        eval: |p, xs| pointwise(xs, |v| quasistatic::cor_eq6_3(v, p.get("c"), p.get("d1"), p.get("d2"))),
    },
    Spec {
        name: "kuwabara_kono",
        description: "3D Kuwabara–Kono, Eq 1.9: e(v) = 1 − 1.009 (5/2) κ̃_c (v/(κ_c³ m_eff²))^(1/5)",
        arg: ("v", "speed"),
        params: &[
            ("kappa_c", 1.0, "force/length^(3/2)", "elastic κ_c"),
            ("kappa_c_tilde", 0.004, "force·time/length^(3/2)", "dissipative κ̃_c"),
            ("m_eff", 1.0, "mass", "reduced mass"),
        ],
        eval: |p, xs| {
            pointwise(xs, |v| {
                quasistatic::kuwabara_kono_eq1_9(v, p.get("kappa_c"), p.get("kappa_c_tilde"), p.get("m_eff"))
            })
        },
    },
    Spec {
        name: "plastic",
        description: "2D plastic-deformation scaling, Eq 2.8: e(v) ∼ v^(−1/3) (O(1) factors = 1)",
        arg: ("v", "c"),
        params: &[
            ("p_d", 1.0, "m c²/R²", "mean dynamic contact pressure"),
            ("R", 1.0, "R", "disk radius"),
            ("E", 1.0, "m c²/R²", "Young's modulus"),
            ("M", 1.0, "m", "disk mass"),
        ],
        eval: |p, xs| pointwise(xs, |v| plastic::cor_eq2_8(v, p.get("p_d"), p.get("R"), p.get("E"), p.get("M"))),
    },
    Spec {
        name: "walton",
        description: "Walton, Eq 4.3/A.10: β(cot γ) with β0 and crossover γ0",
        arg: ("cot_gamma", "1"),
        params: &[
            ("mu0", 0.18, "1", "friction coefficient μ0"),
            ("e", 0.8, "1", "normal restitution"),
            ("beta0", 0.56, "1", "saturation value β0"),
            ("k", 3.0, "1", "1 + mR²/I (3 for a uniform disk)"),
        ],
        eval: |p, xs| {
            let (mu0, e, b0, k) = (p.get("mu0"), p.get("e"), p.get("beta0"), p.get("k"));
            let mut c = Curve { x: xs.to_vec(), y: Vec::new(), regime: Some(Vec::new()) };
            for &x in xs {
                let (b, r) = walton::beta_eq4_3(x, e, mu0, b0, k)?;
                c.y.push(b);
                c.regime.as_mut().expect("set").push(r.as_str().to_string());
            }
            Ok(c)
        },
    },
    Spec {
        name: "maw",
        description: "Maw–Barber–Fawcett, Eq 4.4–4.6/App. B: β(cot γ) in regimes i, ii, iii",
        arg: ("cot_gamma", "1"),
        params: &[
            ("mu", 0.18, "1", "friction coefficient μ"),
            ("e", 0.8, "1", "normal restitution"),
            ("eta", 1.015, "1", "η of Eq B.5"),
            ("beta_x", 3.02, "1", "tangential inertia coefficient (Eq B.2)"),
            ("beta_z", 1.0, "1", "normal inertia coefficient (Eq B.2)"),
        ],
        eval: |p, xs| {
            let m = maw::MawParams::new(p.get("mu"), p.get("e"), p.get("eta"), p.get("beta_x"), p.get("beta_z"))?;
            let mut c = Curve { x: xs.to_vec(), y: Vec::new(), regime: Some(Vec::new()) };
            for &x in xs {
                let o = m.beta(x)?;
                c.y.push(o.beta);
                c.regime.as_mut().expect("set").push(o.regime.as_str().to_string());
            }
            Ok(c)
        },
    },
    Spec {
        name: "square_lattice_young",
        description: "Square lattice NN+NNN, Eq 4.1/C.14: E along n = (cos φ, sin φ)",
        arg: ("phi", "rad"),
        params: &[
            ("k1", 1.0, "m c²/R²", "nearest-neighbour spring"),
            ("k2", 0.5, "m c²/R²", "next-nearest-neighbour spring"),
        ],
        eval: |p, xs| pointwise(xs, |f| square_lattice::young_eq_c14(p.get("k1"), p.get("k2"), f.cos(), f.sin())),
    },
    Spec {
        name: "square_lattice_poisson",
        description: "Square lattice NN+NNN, Eq 4.2/C.17: ν along n = (cos φ, sin φ)",
        arg: ("phi", "rad"),
        params: &[
            ("k1", 1.0, "m c²/R²", "nearest-neighbour spring"),
            ("k2", 0.5, "m c²/R²", "next-nearest-neighbour spring"),
        ],
        eval: |p, xs| pointwise(xs, |f| square_lattice::poisson_eq_c17(p.get("k1"), p.get("k2"), f.cos(), f.sin())),
    },
    Spec {
        name: "louge_e",
        description: "Louge–Adams tilt, Eq 5.3–5.8 → 5.5 (5.3, 5.8 corrected): e(Ψ1) at constant μ",
        arg: ("psi1", "1"),
        params: &[
            ("mu", 0.2, "1", "measured friction coefficient"),
            ("nu", 0.075, "1", "Poisson's ratio of the wall"),
            ("xc", 0.55, "R", "|x_c − x_a|"),
            ("e_alpha", 0.95, "1", "restitution against the tilted surface"),
            ("k", 3.0, "1", "1 + mR²/I in Eq 5.7"),
        ],
        eval: |p, xs| {
            let t = louge_tilt::TiltParams {
                nu: p.get("nu"),
                xc_xa: p.get("xc"),
                e_alpha: p.get("e_alpha"),
                k: p.get("k"),
            };
            pointwise(xs, |x| louge_tilt::cor_of_psi1(x, p.get("mu"), &t))
        },
    },
    Spec {
        name: "louge_mu",
        description: "Jag friction law, Eq 5.10: μ(Ψ1)",
        arg: ("psi1", "1"),
        params: &[
            ("zeta", 0.397, "1", "ζ (Fig 5.4 fit)"),
            ("eta_t_rho", 0.163, "c/R", "η_t ρ (Fig 5.4 fit)"),
            ("v0", 0.1, "c", "impact speed |v(0)|"),
            ("e", 1.0, "1", "normal restitution at that Ψ1"),
        ],
        eval: |p, xs| {
            pointwise(xs, |x| {
                louge_tilt::friction_eq5_10(x, p.get("v0"), p.get("zeta"), p.get("eta_t_rho"), p.get("e"))
            })
        },
    },
    Spec {
        name: "louge_tan_alpha",
        description: "Louge–Adams tilt, Eq 5.3 (corrected) + 5.4: tan α(μ)",
        arg: ("mu", "1"),
        params: &[("nu", 0.075, "1", "Poisson's ratio of the wall"), ("xc", 0.55, "R", "|x_c − x_a|")],
        eval: |p, xs| {
            pointwise(xs, |mu| {
                check_mu("mu", mu)?;
                louge_tilt::tan_alpha_eq5_4(louge_tilt::theta_eq5_3(p.get("nu"), mu)?, p.get("xc"), 1.0)
            })
        },
    },
    Spec {
        name: "hertz_friction_pressure",
        description: "Rigid disk sliding on a half-space, Eq D.14 (with D.2, D.6, D.10, D.13): p(s), s = x/a",
        arg: ("s", "1"),
        params: &[
            ("mu", 0.3, "1", "friction coefficient"),
            ("nu", 0.075, "1", "Poisson's ratio of the half-space"),
            ("P", 7e-3, "m c²/R", "load per unit thickness"),
            ("E", E_RL, "m c²/R²", "Young's modulus of the half-space"),
            ("R", 1.0, "R", "disk radius"),
        ],
        eval: |p, xs| {
            let m = hertz_friction::exponent_rigid_disk(p.get("nu"), p.get("mu"))?;
            let ay = hertz_friction::a_y_eq_d2(f64::INFINITY, 0.0, p.get("E"), p.get("nu"))?;
            super::check_positive("R", p.get("R"))?;
            let a = hertz_friction::half_width_eq_d13(p.get("P"), 1.0 / p.get("R"), ay, m)?;
            pointwise(xs, |s| hertz_friction::pressure_eq_d14(s, p.get("P"), a, m))
        },
    },
];

fn info(s: &Spec) -> CurveInfo {
    CurveInfo {
        name: s.name,
        description: s.description,
        argument: ArgumentInfo { name: s.arg.0, unit: s.arg.1 },
        params: s
            .params
            .iter()
            .map(|&(name, default, unit, description)| ParamInfo { name, default, unit, description })
            .collect(),
    }
}

/// Every curve [`evaluate`] knows, with its argument and parameters (defaults are the
/// dissertation's values where it gives them).
pub fn catalog() -> Vec<CurveInfo> {
    SPECS.iter().map(info).collect()
}

/// Evaluates the curve `name` at the arguments `xs` with parameters `params` (missing ones
/// take their defaults; a later duplicate overrides an earlier one).
///
/// Errors: unknown curve (lists the valid names), unknown parameter (lists the curve's
/// parameters), non-finite values, μ ≤ 0, e ∉ (0, 1.5], ν ∉ (−1, 0.5), and any argument
/// outside a formula's domain (named after the argument).
///
/// ```
/// use restitution::theory::evaluate;
/// let p: Vec<(String, f64)> =
///     [("mu", 0.18), ("e", 0.8), ("eta", 1.015), ("beta_x", 3.02), ("beta_z", 1.0)]
///         .iter().map(|(k, v)| (k.to_string(), *v)).collect();
/// let xs: Vec<f64> = (0..100).map(|i| 0.1 + 9.9 * i as f64 / 99.0).collect();
/// let c = evaluate("maw", &p, &xs).unwrap();
/// assert_eq!(c.y.len(), 100);
/// assert_eq!(c.regime.as_ref().unwrap()[0], "iii");
/// assert_eq!(c.regime.as_ref().unwrap()[99], "i");
/// ```
pub fn evaluate(name: &str, params: &[(String, f64)], xs: &[f64]) -> Result<Curve, ParamError> {
    let Some(spec) = SPECS.iter().find(|s| s.name == name) else {
        let names: Vec<&str> = SPECS.iter().map(|s| s.name).collect();
        return Err(ParamError::new("name", format!("unknown theory `{name}`; valid: {}", names.join(", "))));
    };
    let mut resolved: Vec<(&'static str, f64)> = spec.params.iter().map(|&(n, d, _, _)| (n, d)).collect();
    for (k, v) in params {
        let Some(slot) = resolved.iter_mut().find(|(n, _)| n == k) else {
            let names: Vec<&str> = spec.params.iter().map(|p| p.0).collect();
            return Err(ParamError::new(
                k.as_str(),
                format!("unknown parameter for `{name}`; valid: {}", names.join(", ")),
            ));
        };
        slot.1 = *v;
    }
    for &(n, v) in &resolved {
        if !v.is_finite() {
            return Err(ParamError::new(n, format!("{v}: must be finite")));
        }
        match n {
            "mu" | "mu0" => check_mu(n, v)?,
            "e" | "e_alpha" => check_e(n, v)?,
            "nu" | "nu1" | "nu2" => check_nu(n, v)?,
            _ => {}
        }
    }
    if let Some(x) = xs.iter().find(|x| !x.is_finite()) {
        return Err(ParamError::new(spec.arg.0, format!("{x}: must be finite")));
    }
    (spec.eval)(&P(&resolved), xs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ps(v: &[(&str, f64)]) -> Vec<(String, f64)> {
        v.iter().map(|(k, x)| (k.to_string(), *x)).collect()
    }

    /// A sensible grid of the argument for each curve.
    fn grid(name: &str) -> Vec<f64> {
        let (a, b) = match name {
            "hertz2d_h" | "hertz2d_xi_b" => (4e-3, 1e-2),
            "hertz2d_force" => (1e-7, 1e-5),
            "hertz3d_h" | "hertz3d_contact_time" | "kuwabara_kono" => (0.1, 2.0),
            "contact_time_2d" | "cor_eq1_12" | "cor_eq6_3" | "plastic" => (3e-3, 5e-2),
            "walton" | "maw" => (0.1, 10.0),
            "square_lattice_young" | "square_lattice_poisson" => (0.0, 1.5),
            "louge_e" | "louge_mu" => (0.1, 8.0),
            "louge_tan_alpha" => (0.05, 1.0),
            "hertz_friction_pressure" => (-1.0, 1.0),
            other => panic!("no grid for {other}"),
        };
        (0..50).map(|i| a + (b - a) * i as f64 / 49.0).collect()
    }

    #[test]
    fn every_curve_evaluates_with_defaults() {
        for c in catalog() {
            let xs = grid(c.name);
            let curve = evaluate(c.name, &[], &xs).unwrap_or_else(|e| panic!("{}: {e}", c.name));
            assert_eq!(curve.y.len(), xs.len());
            assert!(curve.y.iter().all(|y| y.is_finite()), "{}", c.name);
            assert!(!c.description.is_empty() && !c.argument.unit.is_empty());
            // Serializes to JSON.
            let j = serde_json::to_string(&curve).unwrap();
            assert!(j.contains("\"x\""));
        }
    }

    #[test]
    fn maw_at_fig4_7_parameters() {
        let p = ps(&[("mu", 0.18), ("e", 0.8), ("eta", 1.015), ("beta_x", 3.02), ("beta_z", 1.0)]);
        let xs: Vec<f64> = (0..200).map(|i| 0.1 + 9.9 * i as f64 / 199.0).collect();
        let c = evaluate("maw", &p, &xs).unwrap();
        let r = c.regime.unwrap();
        for want in ["i", "ii", "iii"] {
            assert!(r.iter().any(|x| x == want), "missing regime {want}");
        }
        // β is continuous along the grid (no jumps larger than the local slope allows).
        for w in c.y.windows(2) {
            assert!((w[1] - w[0]).abs() < 0.1, "{w:?}");
        }
    }

    #[test]
    fn clear_errors() {
        let e = evaluate("nope", &[], &[1.0]).unwrap_err();
        assert!(e.to_string().contains("unknown theory `nope`") && e.to_string().contains("maw"), "{e}");
        let e = evaluate("maw", &ps(&[("muu", 0.1)]), &[1.0]).unwrap_err();
        assert_eq!(e.name, "muu");
        assert!(e.reason.contains("valid: mu, e, eta, beta_x, beta_z"), "{e}");
        assert_eq!(evaluate("maw", &ps(&[("mu", 0.0)]), &[1.0]).unwrap_err().name, "mu");
        assert_eq!(evaluate("walton", &ps(&[("mu0", -0.1)]), &[1.0]).unwrap_err().name, "mu0");
        assert_eq!(evaluate("maw", &ps(&[("e", 1.6)]), &[1.0]).unwrap_err().name, "e");
        assert_eq!(evaluate("maw", &ps(&[("e", 0.0)]), &[1.0]).unwrap_err().name, "e");
        assert!(evaluate("maw", &ps(&[("e", 1.5)]), &[1.0]).is_ok());
        assert_eq!(evaluate("hertz2d_h", &ps(&[("nu", 0.5)]), &[1e-3]).unwrap_err().name, "nu");
        assert_eq!(evaluate("hertz2d_h", &ps(&[("nu", -1.0)]), &[1e-3]).unwrap_err().name, "nu");
        assert_eq!(evaluate("maw", &[], &[f64::NAN]).unwrap_err().name, "cot_gamma");
        assert_eq!(evaluate("maw", &[], &[-1.0]).unwrap_err().name, "cot_gamma");
        assert_eq!(evaluate("hertz2d_force", &[], &[10.0]).unwrap_err().name, "h");
    }
}
