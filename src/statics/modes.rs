//! Small-vibration modes of a free lattice in any dimension: the eigenvalues of `M⁻¹K`, K the
//! Hessian of the spring energy at rest (the 2D model-A disk against model B's continuum
//! modes, the 3D spheres against Lamb's, [`crate::theory::lamb`]).
//!
//! K is assembled from one `D × D` block per spring, `K_b = V''(x) ûûᵀ + (V'(x)/r)(I − ûûᵀ)`
//! ([`spring_block_d`]; in 2D the same block as [`super::spring_block`]), and diagonalised
//! densely with faer's self-adjoint eigensolver (equal masses: `ω² = eig(K)/m`) up to
//! [`DENSE_MAX_DOF`] degrees of freedom (memory `8·dof²` bytes, time ∝ dof³). Beyond it, up to [`SPARSE_MAX_DOF`], the lowest modes
//! come from **shift-invert subspace iteration** ([`lowest_sparse`]): K + sI (s = 10⁻⁶ of
//! K's Gershgorin bound, so that the rigid modes stay separate and the factor is positive
//! definite) is factored once by faer's sparse Cholesky (AMD ordering), and a block of
//! `count + rigid + guard` vectors is multiplied by its inverse, orthonormalised and
//! Rayleigh–Ritz-projected on K until every wanted Ritz pair's residual ‖Kx − θx‖ is below
//! 10⁻⁹ of the bound (each solve and the projection on one thread, from a fixed start, so
//! the result is deterministic).
//!
//! The free body has `D(D + 1)/2` rigid modes (translations and rotations) at ω = 0; they
//! are counted as the eigenvalues below `ZERO_TOL × the largest`, and a count above the rigid
//! number is reported ([`FreeModes::zero_modes`]): a mechanism of the network.

use faer::Mat;

use crate::error::ParamError;
use crate::lattice::{Dim, Lattice, Space};

/// Largest number of degrees of freedom diagonalised densely. Beyond it the sparse path is the
/// faster (measured 2026-12-25, one thread: the FCC sphere of R/a = 6, 10 767 degrees of
/// freedom, 195 s dense; R/a = 8, 25 767, 21 s sparse; R/a = 4, 3 183, 5.2 s dense).
pub const DENSE_MAX_DOF: usize = 3_000;
/// Largest number of degrees of freedom of the sparse shift-invert path: the FCC sphere of
/// R/a = 16 (68 569 points, 205 707 degrees of freedom). The Cholesky factor of a 3D lattice
/// grows as dof^(4/3): 1.7 GB of memory at R/a = 12 (86 691 degrees of freedom, 35 s).
pub const SPARSE_MAX_DOF: usize = 220_000;
/// Subspace iterations before the sparse path gives up.
pub const SPARSE_MAX_ITER: usize = 400;
/// Eigenvalues below this fraction of the largest count as zero modes.
pub const ZERO_TOL: f64 = 1e-9;

/// Tangent stiffness block of one spring with bond vector `d = r_j − r_i` in D dimensions,
/// `K = V'' ûûᵀ + (V'/r)(I − ûûᵀ)`, `V' = ka x + kb x³` (Eq 1.14), `V'' = ka + 3kb x²`,
/// `x = r − l0`.
pub fn spring_block_d<const D: usize>(ka: f64, kb: f64, l0: f64, d: [f64; D]) -> [[f64; D]; D] {
    let r = d.iter().map(|c| c * c).sum::<f64>().sqrt();
    let x = r - l0;
    let g = x * (ka + kb * x * x) / r;
    let k_axial = ka + 3.0 * kb * x * x;
    let u = d.map(|c| c / r);
    std::array::from_fn(|a| std::array::from_fn(|b| (k_axial - g) * u[a] * u[b] + if a == b { g } else { 0.0 }))
}

/// The lowest vibration modes of a free lattice.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FreeModes {
    /// Angular frequencies ω of the non-rigid modes, ascending (the first `count` asked for),
    /// in the lattice's units (`√(k/m)` per unit length ratio).
    pub omega: Vec<f64>,
    /// Eigenvalues counted as zero (`D(D+1)/2` for a rigid free body).
    pub zero_modes: usize,
    /// Degrees of freedom diagonalised.
    pub dof: usize,
}

/// The `count` lowest non-rigid frequencies of `lattice` with every bond a linear spring of
/// constant `k` and natural length its `rest`, and every point of mass `m`, at the built
/// positions (stressed if the positions do not match the rest lengths).
///
/// # Errors
/// [`ParamError`] naming `k` or `m` (not finite and > 0), `count` (0, or more than the
/// non-rigid modes), or `lattice` (more than [`SPARSE_MAX_DOF`] degrees of freedom, or the
/// sparse path failing: see [`lowest_sparse`]). Up to [`DENSE_MAX_DOF`] the eigensolve is
/// dense, beyond it [`lowest_sparse`].
pub fn free_modes<const D: usize>(lattice: &Lattice<D>, k: f64, m: f64, count: usize) -> Result<FreeModes, ParamError>
where
    Dim<D>: Space,
{
    for (name, v) in [("k", k), ("m", m)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ParamError::new(name, format!("{v}: must be finite and > 0")));
        }
    }
    let dof = D * lattice.points.len();
    if dof > SPARSE_MAX_DOF {
        return Err(ParamError::new(
            "lattice",
            format!(
                "{} points × {D} = {dof} degrees of freedom: above the sparse limit {SPARSE_MAX_DOF}",
                lattice.points.len()
            ),
        ));
    }
    let rigid = D * (D + 1) / 2;
    if count == 0 || count + rigid > dof {
        return Err(ParamError::new("count", format!("{count}: must lie in [1, {}]", dof.saturating_sub(rigid))));
    }
    if dof > DENSE_MAX_DOF {
        return lowest_sparse(lattice, k, m, count);
    }
    let mut kmat = Mat::<f64>::zeros(dof, dof);
    for b in &lattice.bonds {
        let (i, j) = (b.i as usize, b.j as usize);
        let (pi, pj) = (lattice.points[i], lattice.points[j]);
        let d: [f64; D] = std::array::from_fn(|c| pj[c] - pi[c]);
        let blk = spring_block_d(k, 0.0, b.rest, d);
        for a in 0..D {
            for c in 0..D {
                let v = blk[a][c];
                kmat[(D * i + a, D * i + c)] += v;
                kmat[(D * j + a, D * j + c)] += v;
                kmat[(D * i + a, D * j + c)] -= v;
                kmat[(D * j + a, D * i + c)] -= v;
            }
        }
    }
    let ev = eigenvalues_sequential(kmat.as_ref())
        .map_err(|e| ParamError::new("lattice", format!("eigensolver failed: {e:?}")))?;
    let top = ev.last().copied().unwrap_or(0.0).abs();
    let zero_modes = ev.iter().take_while(|&&v| v.abs() <= ZERO_TOL * top).count();
    let omega = ev.iter().skip(zero_modes).take(count).map(|&v| (v.max(0.0) / m).sqrt()).collect();
    Ok(FreeModes { omega, zero_modes, dof })
}

/// The `count` lowest non-rigid modes of `lattice` by shift-invert subspace iteration (module
/// docs), for lattices beyond [`DENSE_MAX_DOF`]; the same result as the dense path to the
/// convergence tolerance (test `sparse_path_matches_the_dense_one`).
///
/// # Errors
/// [`ParamError`] naming `lattice` if the shifted matrix cannot be factored or the iteration
/// does not converge in [`SPARSE_MAX_ITER`] steps, and `count` as [`free_modes`].
pub fn lowest_sparse<const D: usize>(
    lattice: &Lattice<D>,
    k: f64,
    m: f64,
    count: usize,
) -> Result<FreeModes, ParamError>
where
    Dim<D>: Space,
{
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymmetricOrdering};
    use faer::sparse::{SparseColMat, Triplet};
    use faer::{Conj, Par, Side};
    let n = D * lattice.points.len();
    let rigid = D * (D + 1) / 2;
    if count == 0 || count + rigid > n {
        return Err(ParamError::new("count", format!("{count}: must lie in [1, {}]", n.saturating_sub(rigid))));
    }
    let fail = |why: String| ParamError::new("lattice", why);
    let blocks: Vec<(usize, usize, [[f64; D]; D])> = lattice
        .bonds
        .iter()
        .map(|b| {
            let (i, j) = (b.i as usize, b.j as usize);
            let (pi, pj) = (lattice.points[i], lattice.points[j]);
            (i, j, spring_block_d(k, 0.0, b.rest, std::array::from_fn(|c| pj[c] - pi[c])))
        })
        .collect();
    // K x, from the blocks: (K x)_i = Σ_b B (x_i − x_j), (K x)_j = −Σ_b B (x_i − x_j).
    let apply = |x: &[f64], y: &mut [f64]| {
        y.fill(0.0);
        for (i, j, blk) in &blocks {
            for a in 0..D {
                let g: f64 = (0..D).map(|c| blk[a][c] * (x[D * i + c] - x[D * j + c])).sum();
                y[D * i + a] += g;
                y[D * j + a] -= g;
            }
        }
    };
    // Gershgorin bound of K and the shift.
    let mut row = vec![0.0f64; n];
    for (i, j, blk) in &blocks {
        for a in 0..D {
            let r: f64 = (0..D).map(|c| blk[a][c].abs()).sum();
            row[D * i + a] += 2.0 * r;
            row[D * j + a] += 2.0 * r;
        }
    }
    let bound = row.iter().fold(0.0f64, |x, &y| x.max(y));
    let shift = 1e-6 * bound;
    // Lower triangle of K + sI.
    let mut entries: Vec<Triplet<usize, usize, f64>> = (0..n).map(|d| Triplet::new(d, d, shift)).collect();
    for (i, j, blk) in &blocks {
        for a in 0..D {
            for c in 0..D {
                let v = blk[a][c];
                for (r, col, val) in [
                    (D * i + a, D * i + c, v),
                    (D * j + a, D * j + c, v),
                    (D * j + a, D * i + c, -v),
                    (D * i + a, D * j + c, -v),
                ] {
                    if r >= col {
                        entries.push(Triplet::new(r, col, val));
                    }
                }
            }
        }
    }
    let kmat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &entries)
        .map_err(|e| fail(format!("sparse assembly failed: {e:?}")))?;
    let sym = factorize_symbolic_cholesky(kmat.symbolic(), Side::Lower, SymmetricOrdering::Amd, Default::default())
        .map_err(|e| fail(format!("symbolic Cholesky failed: {e:?}")))?;
    let par = Par::Seq;
    let guard = 10.max(count / 2);
    let p = (count + rigid + guard).min(n);
    let mut values = vec![0.0; sym.len_val()];
    let mut mem = MemBuffer::new(
        sym.factorize_numeric_llt_scratch::<f64>(par, Default::default()).or(sym.solve_in_place_scratch::<f64>(p, par)),
    );
    let llt: LltRef<'_, usize, f64> = sym
        .factorize_numeric_llt(
            &mut values,
            kmat.as_ref(),
            Side::Lower,
            Default::default(),
            par,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .map_err(|e| fail(format!("K + sI is not positive definite ({e:?})")))?;
    // A fixed start: splitmix64 of the index.
    let mix = |mut z: u64| {
        z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut x: Vec<Vec<f64>> = (0..p).map(|c| (0..n).map(|r| mix((c * n + r) as u64)).collect()).collect();
    let want = count + rigid;
    let tol = 1e-9 * bound;
    let mut theta = vec![0.0; p];
    let mut kq = vec![vec![0.0; n]; p];
    for iter in 0..SPARSE_MAX_ITER {
        // Y = (K + sI)⁻¹ X.
        let mut rhs = Mat::<f64>::from_fn(n, p, |r, c| x[c][r]);
        llt.solve_in_place_with_conj(Conj::No, rhs.as_mut(), par, MemStack::new(&mut mem));
        let mut q: Vec<Vec<f64>> = (0..p).map(|c| (0..n).map(|r| rhs[(r, c)]).collect()).collect();
        // Modified Gram–Schmidt, twice.
        for _ in 0..2 {
            for c in 0..p {
                for d in 0..c {
                    let dot: f64 = q[c].iter().zip(&q[d]).map(|(a, b)| a * b).sum();
                    let (lo, hi) = q.split_at_mut(c);
                    for (v, w) in hi[0].iter_mut().zip(&lo[d]) {
                        *v -= dot * w;
                    }
                }
                let norm = q[c].iter().map(|v| v * v).sum::<f64>().sqrt();
                if !(norm > 0.0 && norm.is_finite()) {
                    return Err(fail(format!("subspace iteration lost rank at step {iter}")));
                }
                q[c].iter_mut().for_each(|v| *v /= norm);
            }
        }
        // Rayleigh–Ritz: H = Qᵀ K Q.
        for c in 0..p {
            apply(&q[c], &mut kq[c]);
        }
        let h = nalgebra::DMatrix::<f64>::from_fn(p, p, |r, c| {
            let v: f64 = q[r].iter().zip(&kq[c]).map(|(a, b)| a * b).sum();
            let w: f64 = q[c].iter().zip(&kq[r]).map(|(a, b)| a * b).sum();
            0.5 * (v + w)
        });
        let eig = nalgebra::SymmetricEigen::new(h);
        let mut order: Vec<usize> = (0..p).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let mut worst = 0.0f64;
        for (slot, &o) in order.iter().enumerate() {
            theta[slot] = eig.eigenvalues[o];
            let (xs, kxs) =
                (&mut x[slot], (0..n).map(|r| (0..p).map(|c| kq[c][r] * eig.eigenvectors[(c, o)]).sum::<f64>()));
            for (r, v) in xs.iter_mut().enumerate() {
                *v = (0..p).map(|c| q[c][r] * eig.eigenvectors[(c, o)]).sum();
            }
            if slot < want {
                let res: f64 = kxs.zip(xs.iter()).map(|(kx, x)| (kx - theta[slot] * x).powi(2)).sum::<f64>().sqrt();
                worst = worst.max(res);
            }
        }
        if worst <= tol {
            let zero_modes = theta.iter().take_while(|&&v| v.abs() <= ZERO_TOL * bound).count();
            let omega = theta.iter().skip(zero_modes).take(count).map(|&v| (v.max(0.0) / m).sqrt()).collect();
            return Ok(FreeModes { omega, zero_modes, dof: n });
        }
    }
    Err(fail(format!("shift-invert subspace iteration did not converge in {SPARSE_MAX_ITER} steps")))
}

/// The eigenvalues of the symmetric matrix `a` (its lower triangle), ascending, by faer's
/// dense self-adjoint eigensolver on one thread (`Par::Seq`): faer's default uses every core
/// and its blocked reductions then depend on the thread count, which would make a cached run
/// depend on the machine's load.
///
/// # Errors
/// faer's, if the QR iteration does not converge.
pub fn eigenvalues_sequential(a: faer::MatRef<'_, f64>) -> Result<Vec<f64>, faer::linalg::evd::EvdError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
    let n = a.nrows();
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let par = faer::Par::Seq;
    let mut buf = MemBuffer::new(self_adjoint_evd_scratch::<f64>(n, ComputeEigenvectors::No, par, Default::default()));
    self_adjoint_evd(a, s.as_mut(), None, par, MemStack::new(&mut buf), Default::default())?;
    Ok(s.column_vector().iter().copied().collect())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_random_sphere_without_sliver_bonds_serialises_as_before_the_option() {
        let plain = ModesLattice::RandomSphere { n: 800, seed: 1, sliver_bonds: None };
        assert_eq!(serde_json::to_string(&plain).unwrap(), r#"{"lattice":"random_sphere","n":800,"seed":1}"#);
        let read: ModesLattice = serde_json::from_str(r#"{"lattice":"random_sphere","n":800,"seed":1}"#).unwrap();
        assert_eq!(read, plain);
        let bonded = ModesLattice::RandomSphere { n: 800, seed: 1, sliver_bonds: Some(0.1) };
        assert!(serde_json::to_string(&bonded).unwrap().contains(r#""sliver_bonds":0.1"#));
    }

    #[test]
    fn sparse_path_matches_the_dense_one() {
        let a = 1.0 / 3.0;
        let lat = crate::lattice::fcc_sphere(3.0, a).unwrap();
        let dense = free_modes(&lat, 1.0, 1.0, 12).unwrap();
        let sparse = lowest_sparse(&lat, 1.0, 1.0, 12).unwrap();
        assert_eq!(dense.zero_modes, sparse.zero_modes);
        for (d, s) in dense.omega.iter().zip(&sparse.omega) {
            assert!((d - s).abs() < 1e-7 * d, "dense {d} sparse {s}");
        }
        // Deterministic: the same bits twice.
        assert_eq!(sparse, lowest_sparse(&lat, 1.0, 1.0, 12).unwrap());
    }

    use super::*;
    use crate::lattice::{fcc_sphere, triangular_disk};

    #[test]
    fn block_matches_the_2d_block() {
        for &(ka, kb, l0, d) in &[(1.0, 0.0, 1.0, [0.8, 0.3]), (2.0, 5.0, 0.7, [-0.2, 0.9])] {
            let b = spring_block_d(ka, kb, l0, d);
            let [xx, xy, yy] = super::super::spring_block(ka, kb, l0, d);
            for (u, v) in [(b[0][0], xx), (b[0][1], xy), (b[1][0], xy), (b[1][1], yy)] {
                assert!((u - v).abs() < 1e-14 * v.abs().max(1.0), "{u} vs {v}");
            }
        }
    }

    #[test]
    fn free_bodies_have_exactly_their_rigid_modes() {
        let disk = triangular_disk(5.0, 0.2, 0.0).unwrap();
        assert_eq!(free_modes(&disk, 1.0, 1.0, 4).unwrap().zero_modes, 3);
        let ball = fcc_sphere(2.0, 1.0).unwrap();
        let m = free_modes(&ball, 1.0, 1.0, 10).unwrap();
        assert_eq!(m.zero_modes, 6);
        assert!(m.omega.windows(2).all(|w| w[0] <= w[1]) && m.omega[0] > 0.0);
    }

    #[test]
    fn a_dangling_point_is_a_mechanism() {
        let mut ball = fcc_sphere(2.0, 1.0).unwrap();
        // Add a point bonded to one site only: 2 extra zero modes (its two transverse motions).
        let p = ball.points[1];
        ball.points.push([p[0] + 0.7, p[1], p[2]]);
        let n = ball.points.len() as u32 - 1;
        ball.bonds.push(crate::lattice::Bond { i: 1, j: n, rest: 0.7, class: crate::lattice::BondClass::Nearest });
        assert_eq!(free_modes(&ball, 1.0, 1.0, 4).unwrap().zero_modes, 8);
    }

    #[test]
    fn rejects_bad_input() {
        let ball = fcc_sphere(2.0, 1.0).unwrap();
        assert_eq!(free_modes(&ball, 0.0, 1.0, 4).unwrap_err().name, "k");
        assert_eq!(free_modes(&ball, 1.0, f64::NAN, 4).unwrap_err().name, "m");
        assert_eq!(free_modes(&ball, 1.0, 1.0, 0).unwrap_err().name, "count");
        // Beyond the sparse limit (≈ 82 000 points × 3).
        let big = fcc_sphere(17.0, 1.0).unwrap();
        assert_eq!(free_modes(&big, 1.0, 1.0, 4).unwrap_err().name, "lattice");
    }
}

/// The lattices [`lattice_modes`] builds, each with its continuum counterpart.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "lattice", rename_all = "snake_case", deny_unknown_fields)]
pub enum ModesLattice {
    /// Model A's triangular disk of radius R = `radius_over_d0` spacings (2D; ν = 1/3), against
    /// model B's free-disk modes (Eq 2.5, [`crate::modal::roots`]).
    TriangularDisk {
        /// R / d0.
        radius_over_d0: f64,
    },
    /// The FCC sphere of radius `radius_over_a` cube edges (3D; [`crate::lattice::fcc_sphere`]),
    /// against the continuum sphere with the crystal's cubic constants
    /// ([`crate::theory::rus`], Ritz degree 10; isotropic, it is Lamb's sphere). ν, E and c_s
    /// reported are the Hill averages.
    FccSphere {
        /// R / a.
        radius_over_a: f64,
    },
    /// The random sphere of `n` points ([`crate::lattice::random_ball`], default options, from
    /// `seed`) against Lamb's sphere at the network's own ν and c_s, measured on
    /// [`RANDOM_BARS`] random bars ([`crate::lattice::random_bar3`], `4n` points each, square
    /// section, length 3 widths, the sphere's point density, seeds `seed + 1 …`) by
    /// [`super::bar::stretched_bar`]; their mean is used (their spread is reported).
    RandomSphere {
        /// Points.
        n: usize,
        /// Seed of the sphere (bars: the following seeds).
        seed: u64,
        /// Bond the slivers of cell quality below this, in the sphere and in its bars
        /// ([`crate::lattice::bond_slivers`]); `None` (the default, left out of the JSON):
        /// the Delaunay bonds alone.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        sliver_bonds: Option<f64>,
    },
}

/// Random bars measured per random sphere.
pub const RANDOM_BARS: usize = 3;

/// One lattice mode beside the continuum mode of the same rank.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ModeLine {
    /// The lattice's ω R / c_s (R the nominal radius).
    #[serde(rename = "omega_R_over_cs")]
    pub omega_r_over_cs: f64,
    /// The continuum body's ω R / c_s at the same rank, for the radius `r_eff` (its value at
    /// radius R divided by `r_eff`/R).
    #[serde(rename = "continuum_omega_R_over_cs")]
    pub continuum: f64,
}

/// A lattice's lowest modes against its continuum theory (`restitution lattice-modes`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModesReport {
    /// `triangular_disk` or `fcc_sphere`.
    pub lattice: &'static str,
    /// Dimension.
    pub dim: usize,
    /// Mass points.
    pub points: usize,
    /// Springs.
    pub bonds: usize,
    /// Poisson's ratio used for the continuum (2D: 1/3 exactly; FCC: Hill average).
    pub nu: f64,
    /// Young's modulus (2D: force/length; 3D: force/length²), spring constant 1, R = 1.
    #[serde(rename = "E")]
    pub e: f64,
    /// Mass density (point mass 1).
    pub rho: f64,
    /// Shear wave speed √(μ/ρ).
    pub c_s: f64,
    /// Zener anisotropy 2C44/(C11 − C12) (1: isotropic; random sphere: not measured, 1).
    pub zener: f64,
    /// Random sphere: the bars' E and ν, one entry per bar (empty otherwise).
    pub bars: Vec<(f64, f64)>,
    /// Radius of the continuum body with the lattice's area or volume (N × the area or volume
    /// per point), in units of R.
    pub r_eff: f64,
    /// Zero eigenvalues (rigid modes: 3 in 2D, 6 in 3D; more is a mechanism).
    pub zero_modes: usize,
    /// `model_b` (2D disk), `cubic_ritz` (FCC sphere) or `lamb` (random sphere).
    pub continuum: &'static str,
    /// The lowest non-rigid modes.
    pub modes: Vec<ModeLine>,
}

/// The `count` lowest modes of the lattice (spring constant 1, point mass 1, R = 1) beside the
/// continuum's (module docs).
///
/// # Errors
/// [`ParamError`] naming `radius` (outside the builder's range), `count`, or `lattice` (too
/// large for the dense eigensolver).
pub fn lattice_modes(which: ModesLattice, count: usize) -> Result<ModesReport, ParamError> {
    let lat_err = |e: crate::lattice::LatticeError| ParamError::new("radius", e.to_string());
    match which {
        ModesLattice::TriangularDisk { radius_over_d0 } => {
            let d0 = 1.0 / radius_over_d0;
            let lat = crate::lattice::triangular_disk(radius_over_d0, d0, 0.0).map_err(lat_err)?;
            let fm = free_modes(&lat, 1.0, 1.0, count)?;
            let nu = 1.0 / 3.0;
            // Triangular lattice, spring k, spacing d0: λ = μ = √3 k/4, ρ = 2m/(√3 d0²).
            let mu = 3f64.sqrt() / 4.0;
            let rho = 2.0 / (3f64.sqrt() * d0 * d0);
            let e = 2.0 * mu * (1.0 + nu);
            let c_s = (mu / rho).sqrt();
            let r_eff = (lat.points.len() as f64 / rho / std::f64::consts::PI).sqrt();
            // Model B: ω R/c = x/√(1 − ν²) with c = √(E/ρ); c/c_s = √(2(1 + ν)).
            let to_cs = (2.0 * (1.0 + nu)).sqrt() / (1.0 - nu * nu).sqrt();
            let mut w: Vec<f64> = Vec::new();
            for n in 0..=40u32 {
                for r in crate::modal::roots::first_roots(n, nu, 8) {
                    let mult = if r.kind == crate::modal::roots::RootKind::Coupled { 2 } else { 1 };
                    w.extend(std::iter::repeat_n(r.x * to_cs, mult));
                }
            }
            w.sort_by(f64::total_cmp);
            Ok(report("triangular_disk", 2, &lat, fm, nu, e, rho, c_s, 1.0, r_eff, "model_b", &w))
        }
        ModesLattice::FccSphere { radius_over_a } => {
            // Checked before building: ≈ 4 points per cube of edge a in the ball.
            let estimate = 16.0 * std::f64::consts::PI / 3.0 * radius_over_a.powi(3);
            if radius_over_a.is_finite() && 3.0 * estimate > 1.1 * SPARSE_MAX_DOF as f64 {
                return Err(ParamError::new(
                    "lattice",
                    format!(
                        "R/a = {radius_over_a}: ≈ {estimate:.0} points × 3, above the sparse limit {SPARSE_MAX_DOF}"
                    ),
                ));
            }
            let a = 1.0 / radius_over_a;
            let lat = crate::lattice::fcc_sphere(radius_over_a, a).map_err(lat_err)?;
            let fm = free_modes(&lat, 1.0, 1.0, count)?;
            let c = crate::lattice::FccConstants::new(1.0, a, 1.0);
            let nu = c.nu_hill();
            let r_eff = (3.0 * lat.points.len() as f64 / c.rho / (4.0 * std::f64::consts::PI)).cbrt();
            // The continuum sphere with the crystal's own cubic constants (Ritz, degree 10).
            let cubic = crate::theory::rus::Cubic { c11: c.c11, c12: c.c12, c44: c.c44, rho: c.rho };
            let w: Vec<f64> =
                crate::theory::rus::sphere_frequencies(cubic, 10)?.into_iter().map(|w| w / c.c_s_hill()).collect();
            Ok(report("fcc_sphere", 3, &lat, fm, nu, c.e_hill(), c.rho, c.c_s_hill(), c.zener, r_eff, "cubic_ritz", &w))
        }
        ModesLattice::RandomSphere { n, seed, sliver_bonds } => {
            let treat = |lat: &mut Lattice<3>| -> Result<(), ParamError> {
                if let Some(q) = sliver_bonds {
                    crate::lattice::bond_slivers(lat, q).map_err(|e| ParamError::new("sliver_bonds", e.to_string()))?;
                }
                Ok(())
            };
            use rand::SeedableRng;
            if n.saturating_mul(3) > SPARSE_MAX_DOF {
                return Err(ParamError::new(
                    "lattice",
                    format!("{n} points × 3: above the sparse limit {SPARSE_MAX_DOF}"),
                ));
            }
            let opts = crate::lattice::BallOptions::default();
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            let mut lat = crate::lattice::random_ball(n, 1.0, &opts, &mut rng)
                .map_err(|e| ParamError::new("n", e.to_string()))?;
            treat(&mut lat)?;
            // Point density of the sphere: n over the ball's volume (R = 1).
            let volume_per_point = 4.0 * std::f64::consts::PI / 3.0 / n as f64;
            let n_bar = 4 * n;
            let w = (n_bar as f64 * volume_per_point / 3.0).cbrt();
            let mut bars = Vec::with_capacity(RANDOM_BARS);
            for b in 0..RANDOM_BARS as u64 {
                let mut rng = rand::rngs::StdRng::seed_from_u64(seed.wrapping_add(1 + b));
                let mut bar = crate::lattice::random_bar3(n_bar, w, w, 3.0 * w, &mut rng)
                    .map_err(|e| ParamError::new("n", e.to_string()))?;
                treat(&mut bar)?;
                let m = super::bar::stretched_bar(&bar, 1.0, w * w, 2, &bar.bottom, &bar.top)
                    .map_err(|e| ParamError::new("lattice", format!("bar {b}: {e}")))?;
                bars.push((m.e, m.nu));
            }
            let e = bars.iter().map(|b| b.0).sum::<f64>() / RANDOM_BARS as f64;
            let nu = bars.iter().map(|b| b.1).sum::<f64>() / RANDOM_BARS as f64;
            let rho = 1.0 / volume_per_point;
            let c_s = (e / (2.0 * (1.0 + nu)) / rho).sqrt();
            let fm = free_modes(&lat, 1.0, 1.0, count)?;
            let w = crate::theory::lamb::lowest_frequencies(nu, count, 40)?;
            let mut r = report("random_sphere", 3, &lat, fm, nu, e, rho, c_s, 1.0, 1.0, "lamb", &w);
            r.bars = bars;
            Ok(r)
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn report<const D: usize>(
    name: &'static str,
    dim: usize,
    lat: &Lattice<D>,
    fm: FreeModes,
    nu: f64,
    e: f64,
    rho: f64,
    c_s: f64,
    zener: f64,
    r_eff: f64,
    continuum: &'static str,
    w: &[f64],
) -> ModesReport
where
    Dim<D>: Space,
{
    let modes = fm
        .omega
        .iter()
        .zip(w)
        .map(|(&om, &wc)| ModeLine { omega_r_over_cs: om / c_s, continuum: wc / r_eff })
        .collect();
    ModesReport {
        lattice: name,
        dim,
        points: lat.points.len(),
        bonds: lat.bonds.len(),
        nu,
        e,
        rho,
        c_s,
        zener,
        r_eff,
        zero_modes: fm.zero_modes,
        continuum,
        modes,
        bars: vec![],
    }
}
