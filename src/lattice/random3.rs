//! The random isotropic sphere: random points in a ball joined by a 3D Delaunay
//! tetrahedralisation (simple_delaunay_lib), the three-dimensional counterpart of
//! [`super::random_disk_with`] (Ch. 1.3's recipe, one dimension up).
//!
//! # Conventions (mirroring the 2D disk's, [`super::random`])
//! - Mean spacing `s = (V/n)^{1/3} = R (4π/(3n))^{1/3}`.
//! - Shell ([`BallOptions::shell`], default on; the 2D ring's analogue): `round(4πR²/s²)` of
//!   the n points are put on the sphere as a Fibonacci spiral turned by a random rotation, the
//!   rest are uniform in the ball below the inscribed radius of the shell's convex hull, so
//!   the shell is the whole hull and the surface is a proper sphere. Without it the hull of
//!   uniform points is a polytope of long flat facets.
//! - Caps ([`BallOptions::drop_caps`], default on): Delaunay joins four nearly coplanar shell
//!   points into flat tetrahedra lying on the surface; those whose four corners are all on the
//!   shell are dropped (the 2D disk has no analogue: a triangle of three ring points is never
//!   flat for n ≥ 7), and only the cells face-connected to the body are kept.
//! - Bonds are the edges of the kept cells; natural lengths are the built distances.
//! - Slivers: interior tetrahedra with four nearly coplanar corners (Delaunay in 3D does not
//!   avoid them) are soft to central springs; [`cell_quality`] measures each cell and
//!   [`SliverCensus`] counts them.
//! - Points are renumbered in z-then-y-then-x grid order of cells of size s (locality).

use std::f64::consts::PI;

use rand::{Rng, RngExt};

use super::mesh3::{boundary_facets, face_connected, oriented, volume6};
use super::{Bond, BondClass, Lattice, LatticeError};

/// Options of [`random_ball`] beyond the point count and radius (module docs).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BallOptions {
    /// Put `round(4πR²/s²)` of the n points on the sphere (default true).
    pub shell: bool,
    /// Drop the tetrahedra whose four corners are all shell points (default true).
    pub drop_caps: bool,
}

impl Default for BallOptions {
    fn default() -> Self {
        BallOptions { shell: true, drop_caps: true }
    }
}

/// Shell points for n points in a ball: the sphere's area over s², rounded.
pub fn shell_count(n: usize) -> usize {
    let s2 = (4.0 * PI / (3.0 * n as f64)).powf(2.0 / 3.0);
    (4.0 * PI / s2).round() as usize
}

/// Delaunay tetrahedra of `points` (positively oriented, flat ones dropped), by index.
pub(crate) fn delaunay_tetrahedra(points: &[[f64; 3]]) -> Result<Vec<[u32; 4]>, LatticeError> {
    use simple_delaunay_lib::delaunay_3d::delaunay_struct_3d::DelaunayStructure3D;
    use simple_delaunay_lib::delaunay_3d::simplicial_struct_3d::Node;
    if points.len() < 4 {
        return Err(LatticeError::Invalid {
            name: "n",
            value: points.len() as f64,
            reason: "a tetrahedralisation needs at least 4 points",
        });
    }
    if points.len() > u32::MAX as usize {
        return Err(LatticeError::Invalid { name: "n", value: points.len() as f64, reason: "too many points" });
    }
    if let Some(k) = points.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
        return Err(LatticeError::Triangulation(format!("point {k} has a non-finite coordinate")));
    }
    let mut sorted: Vec<[u64; 3]> = points.iter().map(|p| p.map(f64::to_bits)).collect();
    sorted.sort_unstable();
    let dups = sorted.windows(2).filter(|w| w[0] == w[1]).count();
    if dups > 0 {
        return Err(LatticeError::Triangulation(format!(
            "{dups} of the {} points duplicate another point",
            points.len()
        )));
    }
    let mut dt = DelaunayStructure3D::new();
    dt.insert_vertices(&points.to_vec(), true).map_err(|e| LatticeError::Triangulation(e.to_string()))?;
    let s = dt.get_simplicial();
    let mut out = Vec::with_capacity(s.get_nb_tetrahedra());
    for t in 0..s.get_nb_tetrahedra() {
        let nodes = s.get_tetrahedron(t).map_err(|e| LatticeError::Triangulation(e.to_string()))?.nodes();
        let mut v = [0u32; 4];
        let mut finite = true;
        for (k, n) in nodes.iter().enumerate() {
            match n {
                Node::Value(i) => v[k] = *i as u32,
                Node::Infinity => finite = false,
            }
        }
        if finite && volume6(points, v) != 0.0 {
            out.push(oriented(points, v));
        }
    }
    if out.is_empty() {
        return Err(LatticeError::Triangulation(format!("all {} points are coplanar: no tetrahedron", points.len())));
    }
    Ok(out)
}

/// A uniformly random rotation matrix (a unit quaternion from four normal deviates).
fn random_rotation(rng: &mut impl Rng) -> [[f64; 3]; 3] {
    use rand_distr::{Distribution, StandardNormal};
    let q: [f64; 4] = std::array::from_fn(|_| StandardNormal.sample(rng));
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
    ]
}

/// Random sphere of `n` points and radius `radius` (module docs), drawn from `rng`.
///
/// # Errors
/// [`LatticeError::Invalid`] naming `n` (below 50, or too few for a shell and an interior)
/// or `radius` (not finite and > 0); [`LatticeError::Triangulation`] if the Delaunay library
/// fails.
pub fn random_ball(
    n: usize,
    radius: f64,
    options: &BallOptions,
    rng: &mut impl Rng,
) -> Result<Lattice<3>, LatticeError> {
    if n < 50 {
        return Err(LatticeError::Invalid {
            name: "n",
            value: n as f64,
            reason: "a random ball needs at least 50 points",
        });
    }
    if !(radius.is_finite() && radius > 0.0) {
        return Err(LatticeError::Invalid { name: "radius", value: radius, reason: "must be finite and > 0" });
    }
    let s = radius * (4.0 * PI / (3.0 * n as f64)).cbrt();
    let m = if options.shell { shell_count(n) } else { 0 };
    if options.shell && n < m + m / 2 {
        return Err(LatticeError::Invalid {
            name: "n",
            value: n as f64,
            reason: "too few points for a shell of round(4πR²/s²) points and an interior of half as many",
        });
    }
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(n);
    let mut r_max = radius;
    if m > 0 {
        let rot = random_rotation(rng);
        let golden = PI * (3.0 - 5f64.sqrt());
        for k in 0..m {
            let z = 1.0 - (2 * k + 1) as f64 / m as f64;
            let rho = (1.0 - z * z).sqrt();
            let (sp, cp) = (golden * k as f64).sin_cos();
            let u = [rho * cp, rho * sp, z];
            let p: [f64; 3] =
                std::array::from_fn(|i| radius * (rot[i][0] * u[0] + rot[i][1] * u[1] + rot[i][2] * u[2]));
            points.push(p);
        }
        // The inscribed radius of the shell's hull: the nearest facet plane to the centre.
        let mut with_centre = points.clone();
        with_centre.push([0.0; 3]);
        let tets = delaunay_tetrahedra(&with_centre)?;
        let c = m as u32;
        r_max = f64::INFINITY;
        for t in tets.iter().filter(|t| t.contains(&c)) {
            let f: Vec<[f64; 3]> = t.iter().filter(|&&v| v != c).map(|&v| with_centre[v as usize]).collect();
            let (a, b, d) = (f[0], f[1], f[2]);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
            let nrm = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
            let len = nrm.iter().map(|x| x * x).sum::<f64>().sqrt();
            let dist = (nrm[0] * a[0] + nrm[1] * a[1] + nrm[2] * a[2]).abs() / len;
            r_max = r_max.min(dist);
        }
    }
    while points.len() < n {
        let p: [f64; 3] = std::array::from_fn(|_| radius * (2.0 * rng.random::<f64>() - 1.0));
        if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() < r_max {
            points.push(p);
        }
    }
    let mut cells = delaunay_tetrahedra(&points)?;
    if options.drop_caps && m > 0 {
        cells.retain(|t| t.iter().any(|&v| v as usize >= m));
    }
    // The body: the cells face-connected to the one nearest the centre.
    let seed = (0..cells.len())
        .min_by(|&a, &b| {
            let d = |t: [u32; 4]| {
                let c: [f64; 3] = std::array::from_fn(|i| t.iter().map(|&v| points[v as usize][i]).sum::<f64>());
                c.iter().map(|x| x * x).sum::<f64>()
            };
            d(cells[a]).total_cmp(&d(cells[b]))
        })
        .expect("at least one cell");
    let cells = face_connected(&cells, seed);
    let mut lat = assemble(points, cells, s)?;
    lat.spacing = lat.mean_rest();
    Ok(lat)
}

/// A random bar: `n` points in the box `[0, wx] × [0, wy] × [0, length]`, the six faces populated
/// at the mean spacing `s = (V/n)^{1/3}` (`round(area/s²)` uniform points on each, so the faces
/// are flat hull facets and the end faces are what [`crate::statics::bar`] holds), the rest
/// uniform inside, joined by 3D Delaunay; `bottom` and `top` are the points on z = 0 and
/// z = length. For the static measurement of the random network's E and ν.
///
/// # Errors
/// [`LatticeError::Invalid`] naming `n` (below 100, or fewer than the faces need) or a size
/// (not finite and > 0); [`LatticeError::Triangulation`] if the library fails.
pub fn random_bar3(n: usize, wx: f64, wy: f64, length: f64, rng: &mut impl Rng) -> Result<Lattice<3>, LatticeError> {
    random_box(n, wx, wy, length, 0.5, 0.0, rng)
}

/// Candidate draws per face point before the gap of [`random_box`] is given up for that point.
pub(crate) const MAX_DARTS: usize = 1000;

/// [`random_bar3`] with the faces allowed up to `max_face_share` of the points (a thin slab's
/// faces hold more than half of them at a useful spacing) and, if `face_gap` > 0, each face's
/// points drawn by dart throwing: a candidate closer than `face_gap · s` to a point already on
/// that face is drawn again (at most [`MAX_DARTS`] times, then kept). `face_gap` = 0 draws
/// exactly as [`random_bar3`].
pub(crate) fn random_box(
    n: usize,
    wx: f64,
    wy: f64,
    length: f64,
    max_face_share: f64,
    face_gap: f64,
    rng: &mut impl Rng,
) -> Result<Lattice<3>, LatticeError> {
    if n < 100 {
        return Err(LatticeError::Invalid {
            name: "n",
            value: n as f64,
            reason: "a random bar needs at least 100 points",
        });
    }
    for (name, v) in [("wx", wx), ("wy", wy), ("length", length)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(LatticeError::Invalid { name, value: v, reason: "must be finite and > 0" });
        }
    }
    let size = [wx, wy, length];
    let s = (wx * wy * length / n as f64).cbrt();
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(n);
    let mut ends = (vec![], vec![]);
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        let m = (size[u] * size[v] / (s * s)).round() as usize;
        for side in 0..2 {
            let face_start = points.len();
            let gap2 = (face_gap * s) * (face_gap * s);
            for _ in 0..m {
                let mut p = [0.0; 3];
                p[axis] = side as f64 * size[axis];
                for _ in 0..MAX_DARTS {
                    // Strictly inside the face: edges and corners stay empty (no four coplanar
                    // points on two faces at once).
                    p[u] = size[u] * (0.01 + 0.98 * rng.random::<f64>());
                    p[v] = size[v] * (0.01 + 0.98 * rng.random::<f64>());
                    if face_gap == 0.0
                        || points[face_start..].iter().all(|q| (q[u] - p[u]).powi(2) + (q[v] - p[v]).powi(2) >= gap2)
                    {
                        break;
                    }
                }
                if axis == 2 {
                    if side == 0 { &mut ends.0 } else { &mut ends.1 }.push(points.len());
                }
                points.push(p);
            }
        }
    }
    if points.len() as f64 > max_face_share * n as f64 {
        return Err(LatticeError::Invalid {
            name: "n",
            value: n as f64,
            reason: if max_face_share == 0.5 {
                "too few points: the faces take more than half"
            } else {
                "too few points: the faces take more than the share allowed"
            },
        });
    }
    while points.len() < n {
        points.push(std::array::from_fn(|d| size[d] * rng.random::<f64>()));
    }
    let cells = delaunay_tetrahedra(&points)?;
    let seed = 0;
    let cells = face_connected(&cells, seed);
    // Mark the end points before renumbering: carried through `assemble` by position.
    let lo: std::collections::HashSet<[u64; 3]> = ends.0.iter().map(|&k| points[k].map(f64::to_bits)).collect();
    let hi: std::collections::HashSet<[u64; 3]> = ends.1.iter().map(|&k| points[k].map(f64::to_bits)).collect();
    let mut lat = assemble(points, cells, s)?;
    for (k, p) in lat.points.iter().enumerate() {
        let key = p.map(f64::to_bits);
        if lo.contains(&key) {
            lat.bottom.push(k as u32);
        } else if hi.contains(&key) {
            lat.top.push(k as u32);
        }
    }
    lat.spacing = lat.mean_rest();
    Ok(lat)
}

/// Builds a 3D lattice from points and positively oriented cells: drops points in no cell,
/// renumbers in grid order (cells of size `s`), bonds every cell edge at its built length.
fn assemble(points: Vec<[f64; 3]>, cells: Vec<[u32; 4]>, s: f64) -> Result<Lattice<3>, LatticeError> {
    let mut used = vec![false; points.len()];
    for t in &cells {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let key = |p: [f64; 3]| p.map(|c| (c / s).floor() as i64);
    let mut order: Vec<usize> = (0..points.len()).filter(|&k| used[k]).collect();
    order.sort_by_key(|&k| {
        let g = key(points[k]);
        (g[2], g[1], g[0], k)
    });
    let mut new_id = vec![u32::MAX; points.len()];
    for (new, &old) in order.iter().enumerate() {
        new_id[old] = new as u32;
    }
    let pts: Vec<[f64; 3]> = order.iter().map(|&k| points[k]).collect();
    let cells: Vec<[u32; 4]> = cells.iter().map(|t| t.map(|v| new_id[v as usize])).collect();
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(6 * cells.len());
    for t in &cells {
        for a in 0..4 {
            for b in a + 1..4 {
                pairs.push((t[a].min(t[b]), t[a].max(t[b])));
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let bonds = pairs
        .into_iter()
        .map(|(i, j)| {
            let (p, q) = (pts[i as usize], pts[j as usize]);
            let rest = (0..3).map(|d| (q[d] - p[d]) * (q[d] - p[d])).sum::<f64>().sqrt();
            Bond { i, j, rest, class: BondClass::Nearest }
        })
        .collect();
    let facets = boundary_facets(&cells);
    let mut boundary: Vec<u32> = facets.iter().flatten().copied().collect();
    boundary.sort_unstable();
    boundary.dedup();
    let lat = Lattice { points: pts, bonds, cells, facets, boundary, spacing: s, ..Lattice::default() };
    lat.validate()?;
    Ok(lat)
}

/// Shape quality of a tetrahedron, `6√2 V / ℓ³` with ℓ the root mean square of its six edge
/// lengths: 1 for a regular tetrahedron, 0 for a flat one (a sliver has four nearly coplanar
/// corners and all edges of ordinary length: quality near 0 although no edge is short).
pub fn cell_quality(points: &[[f64; 3]], t: [u32; 4]) -> f64 {
    let mut l2 = 0.0;
    for a in 0..4 {
        for b in a + 1..4 {
            let (p, q) = (points[t[a] as usize], points[t[b] as usize]);
            l2 += (0..3).map(|d| (q[d] - p[d]) * (q[d] - p[d])).sum::<f64>();
        }
    }
    let l = (l2 / 6.0).sqrt();
    std::f64::consts::SQRT_2 * volume6(points, t).abs() / (l * l * l)
}

/// What [`bond_slivers`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct SliverBonds {
    /// Cells of quality below the threshold, inside the body or on its boundary.
    pub slivers: usize,
    /// Bonds added.
    pub added: usize,
}

/// Stiffens the slivers of a built, unstressed tetrahedral lattice with extra bonds: for
/// every cell of [`cell_quality`] below `below` (interior and boundary cells alike) and each
/// of its faces shared with another cell, the corner opposite that face is bonded to the
/// other cell's corner opposite it (the two apices on either side of the face), unless they
/// are bonded already. A sliver's four corners are nearly coplanar, so its own six springs
/// resist the out-of-plane motion of a corner only to second order; the added bond crosses
/// the face to a corner off that plane and resists it to first order. The bonds are
/// `BondClass::Nearest` (the same spring law as every other bond) at their built lengths, so
/// the lattice stays unstressed; the cells are unchanged. Bonds stay sorted by (i, j).
///
/// # Errors
/// [`LatticeError::Invalid`] for `below` outside (0, 1] (the quality's range).
pub fn bond_slivers(lat: &mut Lattice<3>, below: f64) -> Result<SliverBonds, LatticeError> {
    if !(below > 0.0 && below <= 1.0) {
        return Err(LatticeError::Invalid {
            name: "below",
            value: below,
            reason: "a cell quality threshold lies in (0, 1]",
        });
    }
    let mut across: std::collections::HashMap<[u32; 3], Vec<(usize, u32)>> = std::collections::HashMap::new();
    for (c, &t) in lat.cells.iter().enumerate() {
        for (k, f) in super::mesh3::faces(t).into_iter().enumerate() {
            let mut key = f;
            key.sort_unstable();
            across.entry(key).or_default().push((c, t[k]));
        }
    }
    let bonded: std::collections::HashSet<(u32, u32)> = lat.bonds.iter().map(|b| (b.i, b.j)).collect();
    let mut new = std::collections::BTreeSet::new();
    let mut slivers = 0;
    for (c, &t) in lat.cells.iter().enumerate() {
        if cell_quality(&lat.points, t) >= below {
            continue;
        }
        slivers += 1;
        for (k, f) in super::mesh3::faces(t).into_iter().enumerate() {
            let mut key = f;
            key.sort_unstable();
            for &(other, apex) in &across[&key] {
                let pair = (t[k].min(apex), t[k].max(apex));
                if other != c && apex != t[k] && !bonded.contains(&pair) {
                    new.insert(pair);
                }
            }
        }
    }
    let added = new.len();
    for (i, j) in new {
        let (p, q) = (lat.points[i as usize], lat.points[j as usize]);
        let rest = (0..3).map(|d| (q[d] - p[d]) * (q[d] - p[d])).sum::<f64>().sqrt();
        lat.bonds.push(Bond { i, j, rest, class: BondClass::Nearest });
    }
    lat.bonds.sort_by_key(|b| (b.i, b.j));
    Ok(SliverBonds { slivers, added })
}

/// How many cells of a 3D lattice are slivers, inside the body and on its boundary.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SliverCensus {
    /// Cells.
    pub cells: usize,
    /// Cells of quality below 0.1 ([`cell_quality`]) with no boundary facet.
    pub interior_below_0_1: usize,
    /// Cells of quality below 0.1 with at least one boundary facet.
    pub boundary_below_0_1: usize,
    /// Lowest quality of an interior cell.
    pub interior_min: f64,
    /// Median quality.
    pub median: f64,
}

impl SliverCensus {
    /// Counts the slivers of `lat`.
    pub fn of(lat: &Lattice<3>) -> Self {
        let mut on_boundary = std::collections::HashSet::new();
        for f in &lat.facets {
            let mut k = *f;
            k.sort_unstable();
            on_boundary.insert(k);
        }
        let touches = |t: [u32; 4]| {
            super::mesh3::faces(t).iter().any(|f| {
                let mut k = *f;
                k.sort_unstable();
                on_boundary.contains(&k)
            })
        };
        let mut q: Vec<f64> = Vec::with_capacity(lat.cells.len());
        let (mut inner, mut outer, mut inner_min) = (0, 0, f64::INFINITY);
        for &t in &lat.cells {
            let x = cell_quality(&lat.points, t);
            q.push(x);
            let b = touches(t);
            if !b {
                inner_min = inner_min.min(x);
            }
            if x < 0.1 {
                if b {
                    outer += 1;
                } else {
                    inner += 1;
                }
            }
        }
        q.sort_by(f64::total_cmp);
        SliverCensus {
            cells: lat.cells.len(),
            interior_below_0_1: inner,
            boundary_below_0_1: outer,
            interior_min: inner_min,
            median: q.get(q.len() / 2).copied().unwrap_or(f64::NAN),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn ball(n: usize, seed: u64, options: BallOptions) -> Lattice<3> {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        random_ball(n, 1.0, &options, &mut rng).unwrap()
    }

    #[test]
    fn sliver_bonds_cross_the_slivers_faces_and_keep_the_ball_unstressed() {
        let mut lat = ball(800, 3, BallOptions::default());
        let before = lat.bonds.len();
        let census = SliverCensus::of(&lat);
        let r = bond_slivers(&mut lat, 0.1).unwrap();
        assert_eq!(r.slivers, census.interior_below_0_1 + census.boundary_below_0_1);
        assert!(r.slivers > 0 && r.added > 0 && r.added <= 4 * r.slivers, "{r:?}");
        assert_eq!(lat.bonds.len(), before + r.added);
        assert!(lat.bonds.windows(2).all(|w| (w[0].i, w[0].j) < (w[1].i, w[1].j)), "sorted, no duplicate");
        for b in &lat.bonds {
            let (p, q) = (lat.points[b.i as usize], lat.points[b.j as usize]);
            let l = (0..3).map(|d| (q[d] - p[d]).powi(2)).sum::<f64>().sqrt();
            assert!((l - b.rest).abs() < 1e-12, "unstressed");
        }
        lat.validate().unwrap();
        // Idempotent: the added bonds are there the second time.
        assert_eq!(bond_slivers(&mut lat, 0.1).unwrap().added, 0);
        assert!(bond_slivers(&mut lat, 0.0).is_err() && bond_slivers(&mut lat, 1.5).is_err());
    }

    #[test]
    fn ball_is_a_closed_rigid_body_inside_the_sphere() {
        let l = ball(800, 7, BallOptions::default());
        assert!(l.points.len() > 780 && l.points.len() <= 800, "{}", l.points.len());
        assert!(l.points.iter().all(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() <= 1.0 + 1e-12));
        let mut edges = std::collections::HashMap::new();
        for f in &l.facets {
            for e in 0..3 {
                let (a, b) = (f[e], f[(e + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        assert!(edges.values().all(|&c| c == 2), "boundary surface is closed");
        let v: f64 = l.cells.iter().map(|&t| volume6(&l.points, t) / 6.0).sum();
        assert!(v > 0.9 * 4.0 * PI / 3.0 && v < 4.0 * PI / 3.0, "{v}");
        let m = crate::statics::modes::free_modes(&l, 1.0, 1.0, 4).unwrap();
        assert_eq!(m.zero_modes, 6);
    }

    #[test]
    fn same_seed_same_ball() {
        let (a, b) = (ball(500, 3, BallOptions::default()), ball(500, 3, BallOptions::default()));
        assert_eq!(a.points, b.points);
        assert_eq!(a.bonds, b.bonds);
    }

    #[test]
    fn shell_points_are_on_the_sphere_and_interior_below_it() {
        let l = ball(1000, 11, BallOptions::default());
        let on =
            l.points.iter().filter(|p| ((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 1.0).abs() < 1e-12).count();
        let m = shell_count(1000);
        assert!(on <= m && on + 5 >= m, "{on} of {m}");
    }

    #[test]
    fn duplicates_and_small_counts_are_rejected() {
        assert!(matches!(
            delaunay_tetrahedra(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0; 3]]),
            Err(LatticeError::Triangulation(_))
        ));
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        assert!(matches!(
            random_ball(10, 1.0, &BallOptions::default(), &mut rng),
            Err(LatticeError::Invalid { name: "n", .. })
        ));
        assert!(matches!(
            random_ball(100, f64::NAN, &BallOptions::default(), &mut rng),
            Err(LatticeError::Invalid { name: "radius", .. })
        ));
    }

    #[test]
    fn quality_of_regular_and_flat_tetrahedra() {
        let p = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0], [0.0, 0.0, 0.0]];
        assert!((cell_quality(&p, [0, 1, 2, 3]) - 1.0).abs() < 1e-14);
        let flat = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1e-9], [0.0, 1.0, 0.0]];
        assert!(cell_quality(&flat, [0, 1, 2, 3]) < 1e-8);
    }
}
