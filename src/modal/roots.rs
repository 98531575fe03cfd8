//! The frequency equation (Eq 2.5, corrected) and its roots k_{n,l} R.
//!
//! # The determinant
//! With x = kR, y = k'R = x √(2/(1−ν)), s = 1 − ν, P = J_{n−1}, J = J_n the traction-free
//! boundary condition (see the derivation in [`crate::modal`]) is the 2×2 system
//! `[a11 a12; a21 a22] (A, B)ᵀ = 0` of [`boundary_matrix`], whose determinant, times −s/2, is
//!
//! D_n(x) = s²(1−n²) x y P(x)P(y) + x²[x² − 2n(n+1)s] J(x)J(y)
//!        + s[x² − s(1−n²)n] [x P(x)J(y) + y P(y)J(x)]                      (Eq 2.5, corrected)
//!
//! D_n is an entire function of x (products of Bessel functions and polynomials; no ratio
//! J'/J is formed), so it has **no poles**, and its only removable or trivial zero is x = 0
//! (every term carries J_n(x)J_n(y) or x y, which vanish there for n ≥ 1; for n = 1 the zero
//! at 0 is the rigid translation, for n = 0 the rigid rotation, see [`crate::modal::Mode::rigid_modes`]).
//!
//! # Scaling (no spurious sign changes, no underflow)
//! [`scaled_det`] divides D_n by the *positive* column scales
//! a_{n−1}(x) = √(J_{n−1}(x)² + J_n(x)²) and a_{n−1}(y), and by (1 + x²)². Positive factors
//! do not move or create sign changes, and the scaled value is O(1): at large n and small
//! x, J_n(x)J_n(y) would otherwise fall to 10⁻³⁰⁰ and below. A scale of zero is impossible
//! because J_{n−1} and J_n have no common zero.
//!
//! # Bracketing
//! The sign of [`scaled_det`] is sampled on a uniform grid of step [`GRID_STEP`] in x from
//! [`x_start`]`(n, ν)` on; each sign change is refined by [`brent`] to machine precision.
//! For n ≥ 1 the roots are simple (the boundary couples the longitudinal and transverse
//! families — the coupling terms carry the factor n — so their would-be crossings are
//! avoided crossings). For n = 0 the coupling vanishes, D_0 factorises exactly into the
//! radial factor x J_0(x) − (1−ν) J_1(x) and the torsional factor J_2(y), and the two
//! families could in principle touch (a double root without a sign change); therefore n = 0
//! is solved factor by factor ([`roots_n`]) and the two lists are merged.
//!
//! Grid step: the measured minimum spacing of consecutive roots of one scanned function
//! (D_n for n ≥ 1, each factor of D_0) is 0.034 in kR for 0 ≤ n ≤ 60, kR ≤ 60 and
//! ν ∈ {0, 1/3, 0.45} (at n = 1, ν = 0.45, kR ≈ 41.6: an avoided crossing; test
//! `min_root_spacing`), and 0.021 up to kR = 80. The step [`GRID_STEP`] = 0.005 is 4–7×
//! below that; test `grid_refinement_stable` checks that a 4× finer grid gives the same
//! list. Avoided crossings get narrower at large kR/n, so [`scan`] also rescans, with step
//! h/[`REFINE`], the two cells around every grid point where |D| has a local minimum without
//! a sign change, which is how a pair of roots closer than h shows itself (test
//! `hidden_pair_is_found`). For n = 0 the radial and torsional roots come as close as 0.0095,
//! which is why the two factors are scanned separately.

/// Grid step in x = kR for bracketing sign changes of the determinant (see module docs).
pub const GRID_STEP: f64 = 0.005;

/// The 2×2 boundary matrix at x = kR, rows scaled by R²:
/// row 1 is σ_rr (1−ν)/(2μ) (Eq 2.6), row 2 is σ_rφ/μ; columns are the amplitudes (A, B) of
/// the potentials φ = A J_n(kr) cos nφ, ψ = B J_n(k'r) sin nφ.
pub fn boundary_matrix(n: u32, nu: f64, x: f64) -> [[f64; 2]; 2] {
    let s = 1.0 - nu;
    let y = x * (2.0 / s).sqrt();
    let ni = n as i32;
    let nf = n as f64;
    let (jx, jpx) = (super::bessel::jn(ni, x), super::bessel::jn_prime(ni, x));
    let (jy, jpy) = (super::bessel::jn(ni, y), super::bessel::jn_prime(ni, y));
    let a11 = -(s * x * jpx + (x * x - s * nf * nf) * jx);
    let a12 = nf * s * (y * jpy - jy);
    let a21 = -2.0 * nf * (x * jpx - jx);
    let a22 = 2.0 * y * jpy + (y * y - 2.0 * nf * nf) * jy;
    [[a11, a12], [a21, a22]]
}

/// Eq 2.5 as derived (corrected first term), unscaled: D_n(x) = −(1−ν)/2 · det
/// [`boundary_matrix`].
pub fn det_corrected(n: u32, nu: f64, x: f64) -> f64 {
    let (px, jx, py, jy, y) = bessels(n, nu, x);
    combine(n, nu, x, y, px, jx, py, jy)
}

/// Eq 2.5 exactly as printed (first term (1−ν²)(1−n²) κ κ'² J_{n−1}(κ) J_{n−1}(κ')), kept
/// to show the discrepancy: for n = 0 its roots are not those of J_2(k'R) = 0.
pub fn det_printed(n: u32, nu: f64, x: f64) -> f64 {
    let (px, jx, py, jy, y) = bessels(n, nu, x);
    let s = 1.0 - nu;
    let nf = n as f64;
    let m = 1.0 - nf * nf;
    (1.0 - nu * nu) * m * x * y * y * px * py
        + x * x * (x * x - 2.0 * nf * (nf + 1.0) * s) * jx * jy
        + s * (x * x - s * m * nf) * (x * px * jy + y * py * jx)
}

fn bessels(n: u32, nu: f64, x: f64) -> (f64, f64, f64, f64, f64) {
    let y = x * (2.0 / (1.0 - nu)).sqrt();
    let ni = n as i32;
    use super::bessel::jn;
    (jn(ni - 1, x), jn(ni, x), jn(ni - 1, y), jn(ni, y), y)
}

#[allow(clippy::too_many_arguments)]
fn combine(n: u32, nu: f64, x: f64, y: f64, px: f64, jx: f64, py: f64, jy: f64) -> f64 {
    let s = 1.0 - nu;
    let nf = n as f64;
    let m = 1.0 - nf * nf;
    s * s * m * x * y * px * py
        + x * x * (x * x - 2.0 * nf * (nf + 1.0) * s) * jx * jy
        + s * (x * x - s * m * nf) * (x * px * jy + y * py * jx)
}

/// D_n(x) divided by the positive factors a_{n−1}(x) a_{n−1}(y) (1 + x²)² (module docs):
/// same sign and same zeros as [`det_corrected`] for x > 0, O(1) in size.
pub fn scaled_det(n: u32, nu: f64, x: f64) -> f64 {
    let (px, jx, py, jy, y) = bessels(n, nu, x);
    let cx = px.hypot(jx);
    let cy = py.hypot(jy);
    let w = 1.0 + x * x;
    combine(n, nu, x, y, px / cx, jx / cx, py / cy, jy / cy) / (w * w)
}

/// Radial factor of D_0: x J_0(x) − (1−ν) J_1(x) (breathing modes, u_φ = 0).
pub fn radial_factor(nu: f64, x: f64) -> f64 {
    use super::bessel::jn;
    let a = jn(0, x).hypot(jn(1, x));
    (x * jn(0, x) - (1.0 - nu) * jn(1, x)) / (a * (1.0 + x))
}

/// Torsional factor of D_0: J_2(y) with y = x √(2/(1−ν)) (u_r = 0).
pub fn torsional_factor(nu: f64, x: f64) -> f64 {
    use super::bessel::jn;
    let y = x * (2.0 / (1.0 - nu)).sqrt();
    jn(2, y) / jn(2, y).hypot(jn(3, y))
}

/// Which family a root of the n = 0 determinant belongs to (always `Coupled` for n ≥ 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RootKind {
    /// n ≥ 1: longitudinal and transverse potentials coupled by the boundary.
    Coupled,
    /// n = 0, radial (breathing): B = 0, u_φ = 0.
    Radial,
    /// n = 0, torsional: A = 0, u_r = 0.
    Torsional,
}

/// A root x = k_{n,l} R of the frequency equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// Angular order.
    pub n: u32,
    /// Radial index, 0 for the lowest positive root of this n.
    pub l: u32,
    /// x = k_{n,l} R (longitudinal wavenumber times radius).
    pub x: f64,
    /// Family (n = 0 only).
    pub kind: RootKind,
}

/// First grid point for order n: no root lies below it. The lowest mode of order n is the
/// surface (Rayleigh-type) wave with kR ≈ n c_R/c_L, and c_R/c_L > 0.87 c_T/c_L =
/// 0.87 √((1−ν)/2); the start is a third of that (and at most 0.05 for n ≤ 1, whose lowest
/// elastic roots are above 1). Test `no_root_below_start` scans from 10⁻³.
///
/// Toward ν = ±1 the lowest roots crowd to x = 0 (x is kR in units of the longitudinal
/// wavenumber): measured with a 10⁻⁴ grid from 10⁻⁶, the lowest root of order n ≥ 1 tends
/// to (n + 1.46) √(1+ν) as ν → −1 and to (n + 0.35) √((1−ν)/2) as ν → 1 (n = 1: 3.05), and
/// the n = 0 radial root to √(8 (1+ν)/(3+ν)). So the start is also at most
/// 0.3 (n + 1) min(√(1+ν), √((1−ν)/2)), a third of those or less. That bound is above the
/// first one for −0.97 < ν < 0.94, where the start is the first formula alone (test
/// `extreme_poisson_ratios_lose_no_root`).
pub fn x_start(n: u32, nu: f64) -> f64 {
    let s = (1.0 + nu).sqrt().min(((1.0 - nu) / 2.0).sqrt());
    (0.05 + 0.29 * n as f64 * ((1.0 - nu) / 2.0).sqrt()).min(0.3 * (n as f64 + 1.0) * s)
}

/// The grid step for the families whose roots crowd as ν → 1: transverse waves have
/// wavenumber x √(2/(1−ν)), so their roots are spaced ∝ √((1−ν)/2) in x. `h` was
/// calibrated for ν ≤ 0.45 (module docs); above ν = 1/2 it is scaled by √(2 (1−ν)) (1 at
/// ν = 1/2), keeping the same ratio of step to spacing. Below ν = 1/2 it is `h` itself.
pub fn transverse_step(nu: f64, h: f64) -> f64 {
    h * (2.0 * (1.0 - nu)).sqrt().min(1.0)
}

/// Subdivision factor of the local search around a minimum of |f| without sign change.
pub const REFINE: usize = 64;

/// All sign changes of `f` on the grid x0, x0 + h, … ≤ x_end, refined by Brent, stopping
/// after `max_roots` roots. Safety net for pairs of roots closer than h (an avoided
/// crossing): such a pair shows up as a local minimum of |f| at a grid point whose two
/// neighbours have the same sign; there the two neighbouring cells are rescanned with step
/// h/[`REFINE`].
pub fn scan(f: &dyn Fn(f64) -> f64, x0: f64, x_end: f64, h: f64, max_roots: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let at = |i: u64| x0 + i as f64 * h;
    let (mut fa, mut fb) = (f(at(0)), f(at(1)));
    if fa == 0.0 {
        out.push(at(0));
    }
    let mut i = 1u64;
    while out.len() < max_roots && at(i) <= x_end {
        let (a, b) = (at(i - 1), at(i));
        if fb == 0.0 {
            out.push(b);
        } else if fa * fb < 0.0 {
            out.push(brent(f, a, b).expect("sign change brackets a root"));
        }
        let c = at(i + 1);
        let fc = f(c);
        if fa * fb > 0.0 && fb * fc > 0.0 && fb.abs() < fa.abs() && fb.abs() < fc.abs() {
            // Possible hidden pair in [a, c].
            let hh = h / REFINE as f64;
            let mut xa = a;
            let mut ga = fa;
            for k in 1..=2 * REFINE {
                let xb = a + k as f64 * hh;
                let gb = f(xb);
                if ga * gb < 0.0 {
                    out.push(brent(f, xa, xb).expect("sign change brackets a root"));
                }
                xa = xb;
                ga = gb;
            }
        }
        fa = fb;
        fb = fc;
        i += 1;
    }
    out.sort_by(f64::total_cmp);
    out.truncate(max_roots);
    out
}

/// Roots of order n with x ≤ `x_max`, at most `max_roots`, in increasing order, with
/// grid step `h` (use [`GRID_STEP`]).
pub fn roots_n(n: u32, nu: f64, x_max: f64, max_roots: usize, h: f64) -> Vec<Root> {
    let x0 = x_start(n, nu);
    let ht = transverse_step(nu, h);
    if n == 0 {
        let radial = scan(&|x| radial_factor(nu, x), x0, x_max + h, h, max_roots);
        let tors = scan(&|x| torsional_factor(nu, x), x0, x_max + ht, ht, max_roots);
        let mut all: Vec<(f64, RootKind)> = radial
            .into_iter()
            .map(|x| (x, RootKind::Radial))
            .chain(tors.into_iter().map(|x| (x, RootKind::Torsional)))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        all.retain(|r| r.0 <= x_max);
        all.truncate(max_roots);
        return all.into_iter().enumerate().map(|(l, (x, kind))| Root { n, l: l as u32, x, kind }).collect();
    }
    scan(&|x| scaled_det(n, nu, x), x0, x_max + ht, ht, max_roots)
        .into_iter()
        .filter(|&x| x <= x_max)
        .enumerate()
        .map(|(l, x)| Root { n, l: l as u32, x, kind: RootKind::Coupled })
        .collect()
}

/// The first `count` roots of order n (l = 0 … count−1), extending the scan as needed.
pub fn first_roots(n: u32, nu: f64, count: usize) -> Vec<Root> {
    // Roots are spaced by at most ~π apart in x (the longitudinal family alone has spacing
    // → π), so count·π + lowest + margin is always enough; extend if not.
    let mut x_max = x_start(n, nu) + 2.0 * n as f64 + 4.0 * (count as f64 + 2.0);
    loop {
        let r = roots_n(n, nu, x_max, count, GRID_STEP);
        if r.len() >= count {
            return r;
        }
        x_max *= 1.5;
    }
}

/// Brent–Dekker root of `f` on [a, b] (f(a) f(b) ≤ 0), to machine precision in x.
/// Returns `None` if the interval does not bracket a sign change.
pub fn brent(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> Option<f64> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa * fb > 0.0 || !fa.is_finite() || !fb.is_finite() {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb * fc > 0.0 {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 1e-300;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol * m.signum() };
        fb = f(b);
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrected_equals_minus_half_s_det() {
        for nu in [0.0, 1.0 / 3.0, 0.45] {
            for n in [0u32, 1, 2, 7, 30] {
                for x in [0.3, 2.1, 9.7, 31.0] {
                    let a = boundary_matrix(n, nu, x);
                    let d = -(1.0 - nu) / 2.0 * (a[0][0] * a[1][1] - a[0][1] * a[1][0]);
                    let e = det_corrected(n, nu, x);
                    let scale = (1.0 + x * x).powi(2) * (1.0 + (n * n) as f64);
                    assert!((d - e).abs() < 1e-12 * scale, "n={n} nu={nu} x={x}: {d} vs {e}");
                }
            }
        }
    }

    #[test]
    fn printed_eq_2_5_fails_for_n0() {
        // Corrected: roots of D_0 are radial roots and torsional roots J_2(y) = 0.
        let nu: f64 = 1.0 / 3.0;
        let y = 5.135622301840683; // j_{2,1}
        let x = y / (2.0 / (1.0 - nu)).sqrt();
        assert!(det_corrected(0, nu, x).abs() < 1e-12);
        assert!(det_printed(0, nu, x).abs() > 1e-2, "{}", det_printed(0, nu, x));
    }

    #[test]
    fn n0_factorises() {
        let nu: f64 = 0.3;
        let s: f64 = 1.0 - nu;
        for x in [0.5, 1.7, 4.4, 12.0] {
            let y = x * (2.0 / s).sqrt();
            use crate::modal::bessel::jn;
            // D_0 = s x y (x J_0(x) − s J_1(x)) (y J_0(y) − 2 J_1(y)) / 2, and y J_0 − 2 J_1 = −y J_2.
            let f = 0.5 * s * x * y * (x * jn(0, x) - s * jn(1, x)) * (-y * jn(2, y));
            assert!((f - det_corrected(0, nu, x)).abs() < 1e-11 * (1.0 + x.powi(4)));
        }
    }

    #[test]
    fn no_root_below_start() {
        for nu in [0.0, 1.0 / 3.0, 0.45] {
            for n in 1..=60u32 {
                let x0 = x_start(n, nu);
                let r = scan(&|x| scaled_det(n, nu, x), 1e-3, x0, GRID_STEP, 1);
                assert!(r.is_empty(), "n={n} nu={nu}: root {r:?} below start {x0}");
                // The lowest root is well above the start.
                let first = first_roots(n, nu, 1)[0].x;
                assert!(first > 1.5 * x0, "n={n} first {first} start {x0}");
            }
        }
    }

    #[test]
    fn extreme_poisson_ratios_lose_no_root() {
        // Near ν = ±1 the n = 0 radial (ν → −1) and the transverse families (ν → 1) crowd
        // toward x = 0; a scan from a tenth of the start with a 20× finer grid must give the
        // same list (from much lower, J_n underflows and x = 0, a trivial root, shows up).
        for nu in [-0.9999, -0.999, -0.99, 0.99, 0.999, 0.9999] {
            let tol = if nu < -0.99 { 1e-5 } else { 1e-9 };
            for n in [0u32, 1, 2, 5, 10, 30] {
                let got = roots_n(n, nu, 6.0, 8, GRID_STEP);
                let h = transverse_step(nu, GRID_STEP) / 20.0;
                let from = x_start(n, nu) / 10.0;
                let reference: Vec<f64> = if n == 0 {
                    let mut all = scan(&|x| radial_factor(nu, x), from, 6.0, h, 8);
                    all.extend(scan(&|x| torsional_factor(nu, x), from, 6.0, h, 8));
                    all.sort_by(f64::total_cmp);
                    all.truncate(8);
                    all
                } else {
                    scan(&|x| scaled_det(n, nu, x), from, 6.0, h, 8)
                };
                let xs: Vec<f64> = got.iter().map(|r| r.x).collect();
                assert_eq!(xs.len(), reference.len(), "n={n} nu={nu}: {xs:?} vs {reference:?}");
                for (a, b) in xs.iter().zip(&reference) {
                    // The determinant cancels near ν = −1: at ν = −0.99999 the two grids' Brent
                    // roots differ by 1.7·10⁻⁵ relative (n = 10), at ν = −0.999 by 2.5·10⁻⁹ (n = 5).
                    assert!((a - b).abs() < tol * b, "n={n} nu={nu}: {xs:?} vs {reference:?}");
                }
            }
        }
        // The lowest radial root at ν = −0.9999 is the small-x one, √(8 (1+ν)/(3+ν)) to O(x³).
        let nu = -0.9999;
        let first = roots_n(0, nu, 1.0, 1, GRID_STEP)[0];
        assert_eq!(first.kind, RootKind::Radial);
        let approx = (8.0 * (1.0 + nu) / (3.0 + nu)).sqrt();
        assert!((first.x - approx).abs() < 1e-4 * approx, "{} vs {approx}", first.x);
    }

    #[test]
    fn min_root_spacing() {
        // Within each scanned function: D_n for n ≥ 1, each factor of D_0 separately.
        let mut min_gap = f64::INFINITY;
        let mut at = (0, 0.0, 0.0);
        let mut cross0 = f64::INFINITY;
        for nu in [0.0, 1.0 / 3.0, 0.45] {
            use rayon::prelude::*;
            let per_n: Vec<_> =
                (0..=60u32).into_par_iter().map(|n| (n, roots_n(n, nu, 60.0, usize::MAX, GRID_STEP))).collect();
            for (n, r) in per_n {
                for kind in [RootKind::Coupled, RootKind::Radial, RootKind::Torsional] {
                    let xs: Vec<f64> = r.iter().filter(|r| r.kind == kind).map(|r| r.x).collect();
                    for w in xs.windows(2) {
                        if w[1] - w[0] < min_gap {
                            min_gap = w[1] - w[0];
                            at = (n, nu, w[0]);
                        }
                    }
                }
                if n == 0 {
                    for w in r.windows(2) {
                        cross0 = cross0.min(w[1].x - w[0].x);
                    }
                }
            }
        }
        eprintln!("minimum root spacing {min_gap:.4} at (n, nu, x) = {at:?}; n = 0 radial–torsional {cross0:.4}");
        // The plain grid alone resolves every pair in this range; the local-minimum refinement
        // is the safety net beyond it.
        assert!(min_gap > 2.0 * GRID_STEP, "{min_gap} at {at:?}");
    }

    #[test]
    fn hidden_pair_is_found() {
        let f = |x: f64| (x - 1.0003) * (x - 1.0013);
        let r = scan(&f, 0.0, 2.0, GRID_STEP, 10);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!((r[0] - 1.0003).abs() < 1e-14 && (r[1] - 1.0013).abs() < 1e-14);
    }

    #[test]
    fn grid_refinement_stable() {
        let nu = 1.0 / 3.0;
        for n in [0u32, 1, 2, 5, 13, 30, 50] {
            let a = roots_n(n, nu, 60.0, usize::MAX, GRID_STEP);
            let b = roots_n(n, nu, 60.0, usize::MAX, GRID_STEP / 4.0);
            assert_eq!(a.len(), b.len(), "n={n}");
            for (p, q) in a.iter().zip(&b) {
                assert!((p.x - q.x).abs() < 1e-12 * p.x, "n={n}: {} vs {}", p.x, q.x);
            }
        }
    }

    #[test]
    fn known_limits() {
        // n = 0 torsional: J_2(k'R) = 0 → y = j_{2,1} = 5.135622301840683.
        let nu = 1.0 / 3.0;
        let r = roots_n(0, nu, 10.0, 10, GRID_STEP);
        let t: Vec<_> = r.iter().filter(|r| r.kind == RootKind::Torsional).collect();
        let y = t[0].x * (2.0 / (1.0 - nu)).sqrt();
        assert!((y - 5.135622301840683).abs() < 1e-13);
        // Radial: x J_0(x) = (1−ν) J_1(x).
        let rad: Vec<_> = r.iter().filter(|r| r.kind == RootKind::Radial).collect();
        let x = rad[0].x;
        use crate::modal::bessel::jn;
        assert!((x * jn(0, x) - (1.0 - nu) * jn(1, x)).abs() < 1e-14);
        // Roots are zeros of the unscaled determinant too.
        for n in [1u32, 2, 10, 40] {
            for root in first_roots(n, nu, 8) {
                let a = boundary_matrix(n, nu, root.x);
                let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
                let size = (a[0][0] * a[1][1]).abs() + (a[0][1] * a[1][0]).abs();
                assert!(det.abs() < 1e-12 * size, "n={n} x={}", root.x);
            }
        }
    }
}
