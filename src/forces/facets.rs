//! The surface contact of Eq 1.15 in three dimensions: body points against the nearest
//! triangle of an elastic wall's top surface.
//!
//! # The force law
//! Each candidate surface point **p** of the body (a lattice sphere) is pushed out of the wall by
//!
//! ```text
//! F(l_s) = a0 V0 exp(−a0 l_s) n_s,   l_s = |p − q|,   n_s = (p − q)/l_s   (Eq 1.15, 3D)
//! ```
//!
//! where **q** is the point of the wall's surface nearest to **p** — the closest point of the
//! nearest surface triangle — acting while `l_s ≤ l_th` (Eq 1.16), `l_th` the mean natural
//! length of the body's springs, as in 2D ([`super::surface`]). Eq 1.15 is printed for a
//! disk against a chain of wall springs ("the nearest surface spring"); its 3D reading here
//! is "the nearest surface triangle", the only surface element a tetrahedral slab has.
//!
//! Inside a triangle **q** is the foot of the perpendicular and `n_s` the facet's normal; on
//! an edge (the foot outside the triangle, beyond one side) **q** lies on that edge and `n_s`
//! turns from one facet's normal to the next; at a vertex `n_s = (p − v)/|p − v|`. These are
//! the 2D module's interior law, lever rule and endpoint convention in one: the reaction
//! `−F` is shared by the triangle's corners in proportion to the barycentric weights
//! `(w₁, w₂, w₃)` of **q** (interior: all three; on an edge: the two ends by the lever rule;
//! at a vertex: that vertex alone).
//!
//! # Conservation and the potential
//! `Σ wₖ = 1`, so the reactions sum to `−F` (momentum); `Σ wₖ rₖ = q`, so their torque is
//! `−q × F`, and with the action's `p × F` the total is `(p − q) × F = 0` because **F** is
//! along `p − q` (angular momentum). The force on **p** and the reactions are exactly minus
//! the gradient of `V0 exp(−a0 d(p, S))`, `d` the distance from **p** to the surface **S**
//! (the union of the triangles): moving a corner k by δ along `n_s` moves the triangle's
//! plane at **q** by `wₖ δ`, and moving it within the plane does not move the plane. The
//! distance to a union of triangles is a continuous function of **p** and of the corners, so
//! the contact potential has no jump where the nearest triangle or its nearest feature
//! changes (test `the_potential_has_no_jump_across_edges_and_vertices`); its gradient turns
//! where two triangles are equally near (over a valley, as the 2D bisector), and is smooth
//! over a ridge or a peak, where the nearest feature is the shared edge or vertex. As in 2D,
//! the step at `l_th` makes the truncated force conserve the shifted potential
//! `V0 (exp(−a0 l_s) − exp(−a0 l_th))` ([`FacetContact::threshold_energy`]).
//!
//! # Penetration
//! A point whose nearest feature has it on the inner side has crossed the surface:
//! [`Fault::FacetPenetration`]. The side is judged against the feature's pseudo-normal
//! (Bærentzen and Aanæs, IEEE TVCG 11, 243 (2005): the sign of `(p − q)·n` with n the facet
//! normal inside a facet, the sum of the two facets' unit normals on an edge, the
//! angle-weighted sum of the incident facets' unit normals at a vertex, gives the inside of a
//! closed triangle surface). Where the feature lies on the rim of the wall's top surface (an
//! edge with one facet, a vertex on such an edge) no side test is made: a point beyond the rim
//! is beside the wall, as in 2D beyond the chain's ends. A point exactly on the surface is a
//! penetration (the direction is undefined).
//!
//! # Finding the nearest triangle
//! The top surface is a height field over the x–z plane (the wall's normal is +ŷ). At every
//! call the triangles are binned by their current x–z bounding box grown by `l_th` into a
//! grid of cells of the mean edge length; a candidate point looks in its one cell, which holds
//! every triangle within `l_th` of it horizontally. Points above the highest corner plus
//! `l_th` are skipped at once. Cells and triangles are visited in index order, and ties in the
//! distance go to the lower triangle index: the result is a pure function of the positions.

use std::collections::HashMap;

use crate::error::Fault;

/// What one call of [`FacetContact::add_forces`] found.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FacetSummary {
    /// Σ V0 exp(−a0 l_s) over the active points (unshifted; module docs).
    pub energy: f64,
    /// Σ F over the body points: the wall's total push on the body.
    pub force_on_body: [f64; 3],
    /// Body points within `l_th` of the surface.
    pub active: usize,
}

/// The nearest feature of a triangle to a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Feature {
    Face,
    /// Edge between corners (a, b) of the triangle (local indices).
    Edge(usize, usize),
    /// Corner (local index).
    Vertex(usize),
}

/// Eq 1.15 between the surface points of a 3D body and the top surface of a 3D elastic wall
/// (module docs).
#[derive(Clone, Debug)]
pub struct FacetContact {
    body_points: Vec<u32>,
    facets: Vec<[u32; 3]>,
    a0: f64,
    v0: f64,
    l_th: f64,
    max_index: usize,
    /// Facets sharing each edge (sorted corner pair); one facet: a rim edge.
    edge_facets: HashMap<(u32, u32), Vec<u32>>,
    /// Facets incident to each corner, and whether the corner is on the rim.
    vertex_facets: HashMap<u32, (Vec<u32>, bool)>,
    /// Grid cell size (mean edge length at construction).
    cell: f64,
    // Scratch, reused.
    normals: Vec<[f64; 3]>,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    /// The next free slot of each cell while binning.
    cell_fill: Vec<u32>,
}

type V3 = [f64; 3];

#[inline]
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
#[inline]
fn unit(a: V3) -> V3 {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        [0.0; 3]
    }
}

/// The point of triangle (a, b, c) nearest to p: its barycentric weights and feature
/// (Ericson, *Real-Time Collision Detection*, 2005, §5.1.5: Voronoi regions of the corners,
/// then of the edges, then the face).
fn closest_on_triangle(p: V3, a: V3, b: V3, c: V3) -> ([f64; 3], Feature) {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return ([1.0, 0.0, 0.0], Feature::Vertex(0));
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return ([0.0, 1.0, 0.0], Feature::Vertex(1));
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return ([1.0 - v, v, 0.0], Feature::Edge(0, 1));
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return ([0.0, 0.0, 1.0], Feature::Vertex(2));
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return ([1.0 - w, 0.0, w], Feature::Edge(0, 2));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return ([0.0, 1.0 - w, w], Feature::Edge(1, 2));
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    ([1.0 - v - w, v, w], Feature::Face)
}

fn point(q: &[f64], i: u32) -> V3 {
    let k = 3 * i as usize;
    [q[k], q[k + 1], q[k + 2]]
}

fn edge_key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

impl FacetContact {
    /// A contact between `body_points` (global indices of the body's surface points) and the
    /// wall's top surface `facets` (global corner indices, each oriented so that its normal
    /// `(b − a) × (c − a)` points out of the wall, towards the body), with Eq 1.15's `a0`, `v0`
    /// and the range `l_th`. `q0` (interleaved `[x, y, z]`) gives the positions from which the
    /// grid's cell size (the facets' mean edge length) is taken.
    ///
    /// # Errors
    /// [`crate::error::ParamError`] naming the field: a non-positive or non-finite `a0`, `v0`,
    /// `l_th`; no body points or no facets; a facet with a repeated corner, an index outside
    /// `q0`, a body point that is also a facet corner, or facets whose normals point down
    /// (−ŷ) on average (the wrong orientation).
    pub fn new(
        body_points: Vec<u32>,
        facets: Vec<[u32; 3]>,
        a0: f64,
        v0: f64,
        l_th: f64,
        q0: &[f64],
    ) -> Result<Self, crate::error::ParamError> {
        use crate::error::ParamError;
        for (name, x) in [("a0", a0), ("v0", v0), ("l_th", l_th)] {
            if !(x > 0.0 && x.is_finite()) {
                return Err(ParamError::new(name, format!("must be positive and finite, got {x}")));
            }
        }
        if body_points.is_empty() {
            return Err(ParamError::new("body_points", "empty: no body point can touch the wall"));
        }
        if facets.is_empty() {
            return Err(ParamError::new("facets", "empty: the wall has no top surface"));
        }
        let n = q0.len() / 3;
        let max_index = body_points.iter().chain(facets.iter().flatten()).copied().max().unwrap_or(0) as usize;
        if max_index >= n {
            return Err(ParamError::new("facets", format!("index {max_index} outside the {n} points")));
        }
        let mut corner = vec![false; n];
        for f in &facets {
            if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
                return Err(ParamError::new("facets", format!("facet {f:?} repeats a corner")));
            }
            for &v in f {
                corner[v as usize] = true;
            }
        }
        if let Some(&p) = body_points.iter().find(|&&p| corner[p as usize]) {
            return Err(ParamError::new("body_points", format!("point {p} is also a corner of the wall's surface")));
        }
        let mut edge_facets: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        let mut vertex_facets: HashMap<u32, (Vec<u32>, bool)> = HashMap::new();
        let (mut edge_sum, mut edges, mut up) = (0.0, 0usize, 0.0);
        for (k, f) in facets.iter().enumerate() {
            for e in 0..3 {
                let (a, b) = (f[e], f[(e + 1) % 3]);
                edge_facets.entry(edge_key(a, b)).or_default().push(k as u32);
                vertex_facets.entry(a).or_default().0.push(k as u32);
                let d = sub(point(q0, a), point(q0, b));
                edge_sum += dot(d, d).sqrt();
                edges += 1;
            }
            let [a, b, c] = f.map(|v| point(q0, v));
            up += cross(sub(b, a), sub(c, a))[1];
        }
        if !(up > 0.0) {
            return Err(ParamError::new("facets", "their normals point into the wall (−ŷ): orient them outward"));
        }
        for (&(a, b), fs) in &edge_facets {
            if fs.len() == 1 {
                vertex_facets.get_mut(&a).expect("corner").1 = true;
                vertex_facets.get_mut(&b).expect("corner").1 = true;
            }
        }
        let cell = edge_sum / edges as f64;
        Ok(Self {
            body_points,
            facets,
            a0,
            v0,
            l_th,
            max_index,
            edge_facets,
            vertex_facets,
            cell,
            normals: vec![],
            cell_start: vec![],
            cell_items: vec![],
            cell_fill: vec![],
        })
    }

    /// The energy step at `l_th`, `V0 exp(−a0 l_th)` (module docs).
    pub fn threshold_energy(&self) -> f64 {
        self.v0 * (-self.a0 * self.l_th).exp()
    }

    /// Global indices of the body's candidate points.
    pub fn body_points(&self) -> &[u32] {
        &self.body_points
    }

    /// The wall's top-surface triangles (global corners, oriented outward).
    pub fn facets(&self) -> &[[u32; 3]] {
        &self.facets
    }

    /// Adds the contact forces for positions `q` (interleaved `[x, y, z]`) to `f`.
    ///
    /// # Errors
    /// [`Fault::FacetPenetration`] for a body point on the inner side of its nearest feature
    /// (module docs); [`Fault::NonFinite`] for a non-finite position of a facet corner.
    ///
    /// # Panics
    /// If `q` or `f` is too short for the indices given at construction.
    pub fn add_forces(&mut self, q: &[f64], f: &mut [f64]) -> Result<FacetSummary, Fault> {
        let need = 3 * (self.max_index + 1);
        assert!(
            q.len() >= need && f.len() >= need,
            "FacetContact::add_forces: slices too short for point {}",
            self.max_index
        );
        let mut sum = FacetSummary::default();
        // Normals and the x–z grid of the facets.
        let (mut lo, mut hi, mut y_top) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2], f64::NEG_INFINITY);
        self.normals.clear();
        for fc in &self.facets {
            let [a, b, c] = fc.map(|v| point(q, v));
            for p in [a, b, c] {
                if !(p[0].is_finite() && p[1].is_finite() && p[2].is_finite()) {
                    return Err(Fault::NonFinite { what: "position", point: fc[0] as usize });
                }
                lo = [lo[0].min(p[0]), lo[1].min(p[2])];
                hi = [hi[0].max(p[0]), hi[1].max(p[2])];
                y_top = y_top.max(p[1]);
            }
            self.normals.push(cross(sub(b, a), sub(c, a)));
        }
        let (lo, hi) = ([lo[0] - self.l_th, lo[1] - self.l_th], [hi[0] + self.l_th, hi[1] + self.l_th]);
        let nx = (((hi[0] - lo[0]) / self.cell).ceil() as usize).clamp(1, 4096);
        let nz = (((hi[1] - lo[1]) / self.cell).ceil() as usize).clamp(1, 4096);
        let (hx, hz) = ((hi[0] - lo[0]) / nx as f64, (hi[1] - lo[1]) / nz as f64);
        let cx = |x: f64| (((x - lo[0]) / hx).floor().max(0.0) as usize).min(nx - 1);
        let cz = |z: f64| (((z - lo[1]) / hz).floor().max(0.0) as usize).min(nz - 1);
        let span = |fc: &[u32; 3]| {
            let ps = fc.map(|v| point(q, v));
            let (x0, x1) = ps.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[0]), b.max(p[0])));
            let (z0, z1) = ps.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[2]), b.max(p[2])));
            (cx(x0 - self.l_th), cx(x1 + self.l_th), cz(z0 - self.l_th), cz(z1 + self.l_th))
        };
        self.cell_start.clear();
        self.cell_start.resize(nx * nz + 1, 0);
        for fc in &self.facets {
            let (i0, i1, k0, k1) = span(fc);
            for k in k0..=k1 {
                for i in i0..=i1 {
                    self.cell_start[k * nx + i + 1] += 1;
                }
            }
        }
        for c in 1..self.cell_start.len() {
            self.cell_start[c] += self.cell_start[c - 1];
        }
        self.cell_items.clear();
        self.cell_items.resize(self.cell_start[nx * nz] as usize, 0);
        self.cell_fill.clear();
        self.cell_fill.extend_from_slice(&self.cell_start[..nx * nz]);
        for (t, fc) in self.facets.iter().enumerate() {
            let (i0, i1, k0, k1) = span(fc);
            for k in k0..=k1 {
                for i in i0..=i1 {
                    let c = k * nx + i;
                    self.cell_items[self.cell_fill[c] as usize] = t as u32;
                    self.cell_fill[c] += 1;
                }
            }
        }
        let l_th2 = self.l_th * self.l_th;
        for &pi in &self.body_points {
            let p = point(q, pi);
            if !(p[1] <= y_top + self.l_th) || p[0] < lo[0] || p[0] > hi[0] || p[2] < lo[1] || p[2] > hi[1] {
                continue;
            }
            let c = cz(p[2]) * nx + cx(p[0]);
            let mut best: Option<(f64, u32, [f64; 3], Feature, V3)> = None;
            for &t in &self.cell_items[self.cell_start[c] as usize..self.cell_start[c + 1] as usize] {
                let [a, b, cc] = self.facets[t as usize].map(|v| point(q, v));
                let (w, feat) = closest_on_triangle(p, a, b, cc);
                let x = [
                    w[0] * a[0] + w[1] * b[0] + w[2] * cc[0],
                    w[0] * a[1] + w[1] * b[1] + w[2] * cc[1],
                    w[0] * a[2] + w[1] * b[2] + w[2] * cc[2],
                ];
                let d = sub(p, x);
                let d2 = dot(d, d);
                if d2 <= l_th2 && best.is_none_or(|(bd, bt, ..)| d2 < bd || (d2 == bd && t < bt)) {
                    best = Some((d2, t, w, feat, d));
                }
            }
            let Some((d2, t, w, feat, d)) = best else { continue };
            let fc = self.facets[t as usize];
            let penetration = || Fault::FacetPenetration { point: pi as usize, facet: fc.map(|v| v as usize) };
            if d2 == 0.0 {
                return Err(penetration());
            }
            if let Some(n) = self.pseudo_normal(q, t, feat) {
                if dot(n, d) <= 0.0 {
                    return Err(penetration());
                }
            }
            let l = d2.sqrt();
            let e = self.v0 * (-self.a0 * l).exp();
            let s = self.a0 * e / l;
            let force = [s * d[0], s * d[1], s * d[2]];
            for k in 0..3 {
                f[3 * pi as usize + k] += force[k];
                sum.force_on_body[k] += force[k];
            }
            for (c, &v) in fc.iter().enumerate() {
                if w[c] != 0.0 {
                    for k in 0..3 {
                        f[3 * v as usize + k] -= w[c] * force[k];
                    }
                }
            }
            sum.energy += e;
            sum.active += 1;
        }
        Ok(sum)
    }

    /// The pseudo-normal of facet `t`'s feature (module docs), or `None` on the rim.
    fn pseudo_normal(&self, q: &[f64], t: u32, feat: Feature) -> Option<V3> {
        let fc = self.facets[t as usize];
        match feat {
            Feature::Face => Some(self.normals[t as usize]),
            Feature::Edge(a, b) => {
                let fs = &self.edge_facets[&edge_key(fc[a], fc[b])];
                if fs.len() != 2 {
                    return None;
                }
                let (n1, n2) = (unit(self.normals[fs[0] as usize]), unit(self.normals[fs[1] as usize]));
                Some([n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2]])
            }
            Feature::Vertex(a) => {
                let v = fc[a];
                let (fs, rim) = &self.vertex_facets[&v];
                if *rim {
                    return None;
                }
                let pv = point(q, v);
                let mut n = [0.0; 3];
                for &s in fs {
                    let g = self.facets[s as usize];
                    let k = g.iter().position(|&x| x == v).expect("incident");
                    let (u1, u2) = (unit(sub(point(q, g[(k + 1) % 3]), pv)), unit(sub(point(q, g[(k + 2) % 3]), pv)));
                    let angle = dot(u1, u2).clamp(-1.0, 1.0).acos();
                    let m = unit(self.normals[s as usize]);
                    for d in 0..3 {
                        n[d] += angle * m[d];
                    }
                }
                Some(n)
            }
        }
    }

    /// The contact's potential energy `Σ V0 exp(−a0 l_s)` at `q` without forces (for tests
    /// and energy checks); the same search as [`FacetContact::add_forces`].
    ///
    /// # Errors
    /// As [`FacetContact::add_forces`].
    pub fn energy(&mut self, q: &[f64]) -> Result<f64, Fault> {
        let mut g = vec![0.0; q.len()];
        Ok(self.add_forces(q, &mut g)?.energy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A bumpy 4 × 4-square height field (32 triangles, outward +ŷ) with corners 0..25 and
    /// body points after them.
    fn surface(heights: &[f64]) -> (Vec<f64>, Vec<[u32; 3]>) {
        let m = 5;
        let mut q = Vec::new();
        for k in 0..m {
            for i in 0..m {
                q.extend([i as f64 * 0.1, heights[(k * m + i) % heights.len()], k as f64 * 0.1]);
            }
        }
        let id = |i: usize, k: usize| (k * m + i) as u32;
        let mut facets = vec![];
        for k in 0..m - 1 {
            for i in 0..m - 1 {
                // Counter-clockwise seen from +y: (x, z) → normal (b − a) × (c − a) along +y.
                facets.push([id(i, k), id(i, k + 1), id(i + 1, k)]);
                facets.push([id(i + 1, k), id(i, k + 1), id(i + 1, k + 1)]);
            }
        }
        (q, facets)
    }

    fn contact(q: &[f64], facets: Vec<[u32; 3]>, body: Vec<u32>) -> FacetContact {
        FacetContact::new(body, facets, 60.0, 2.0, 0.15, q).unwrap()
    }

    fn heights() -> Vec<f64> {
        (0..25).map(|k| 0.01 * ((k * 7 % 11) as f64 - 5.0) / 5.0).collect()
    }

    #[test]
    fn orientation_is_checked() {
        let (q, facets) = surface(&[0.0]);
        assert!(facets.iter().all(|f| {
            let [a, b, c] = f.map(|v| point(&q, v));
            cross(sub(b, a), sub(c, a))[1] > 0.0
        }));
        let flipped: Vec<[u32; 3]> = facets.iter().map(|f| [f[0], f[2], f[1]]).collect();
        let mut q2 = q.clone();
        q2.extend([0.2, 0.05, 0.2]);
        let e = FacetContact::new(vec![25], flipped, 60.0, 2.0, 0.15, &q2).unwrap_err();
        assert_eq!(e.name, "facets");
        let e = FacetContact::new(vec![3], facets, 60.0, 2.0, 0.15, &q2).unwrap_err();
        assert_eq!(e.name, "body_points");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Forces are minus the gradient of the energy (body point and every corner), and
        /// conserve momentum and angular momentum.
        #[test]
        fn forces_are_the_gradient_and_conserve_momenta(x in 0.02f64..0.38, z in 0.02f64..0.38, y in 0.02f64..0.12) {
            let (mut q, facets) = surface(&heights());
            q.extend([x, y, z]);
            let mut c = contact(&q, facets, vec![25]);
            let mut f = vec![0.0; q.len()];
            let s = c.add_forces(&q, &mut f).unwrap();
            prop_assume!(s.active == 1);
            let (mut p, mut l) = ([0.0; 3], [0.0; 3]);
            for i in 0..26 {
                let r = point(&q, i as u32);
                let fi = [f[3 * i], f[3 * i + 1], f[3 * i + 2]];
                let t = cross(r, fi);
                for k in 0..3 {
                    p[k] += fi[k];
                    l[k] += t[k];
                }
            }
            let scale = s.force_on_body.iter().map(|v| v.abs()).fold(0.0, f64::max);
            prop_assert!(p.iter().all(|v| v.abs() <= 1e-12 * scale), "momentum {p:?}");
            prop_assert!(l.iter().all(|v| v.abs() <= 1e-12 * scale), "angular momentum {l:?}");
            let h = 1e-6;
            for k in 0..q.len() {
                let (mut a, mut b) = (q.clone(), q.clone());
                a[k] += h;
                b[k] -= h;
                let (ea, eb) = (c.energy(&a).unwrap(), c.energy(&b).unwrap());
                let g = -(ea - eb) / (2.0 * h);
                prop_assert!((g - f[k]).abs() <= 1e-5 * (1.0 + scale), "coordinate {k}: −dV = {g}, F = {}", f[k]);
            }
        }
    }

    #[test]
    fn the_potential_has_no_jump_across_edges_and_vertices() {
        let (mut q, facets) = surface(&heights());
        q.extend([0.0; 3]);
        let mut c = contact(&q, facets, vec![25]);
        // Straight paths over the surface, crossing edges, vertices and valleys; sampled at
        // 10⁻⁵ steps, the energy changes by no more than its gradient allows.
        for (start, end) in [
            ([0.03, 0.06, 0.05], [0.37, 0.06, 0.33]),
            ([0.1, 0.05, 0.02], [0.1, 0.05, 0.38]),
            ([0.05, 0.04, 0.3], [0.35, 0.07, 0.1]),
        ] {
            let steps = 40_000;
            let mut last = None;
            for s in 0..=steps {
                let u = s as f64 / steps as f64;
                for k in 0..3 {
                    q[75 + k] = start[k] + u * (end[k] - start[k]);
                }
                let e = c.energy(&q).unwrap();
                if let Some(prev) = last {
                    let ds = ((0..3).map(|k| (end[k] - start[k]).powi(2)).sum::<f64>()).sqrt() / steps as f64;
                    // |dV| ≤ a0 V0 e^{−a0 l} ds ≤ a0 · max(V) · ds, with margin.
                    let bound = 2.0 * 60.0 * e.max(prev) * ds;
                    assert!((e - prev).abs() <= bound, "jump {} at u = {u}", e - prev);
                }
                last = Some(e);
            }
        }
    }

    #[test]
    fn a_point_below_the_surface_is_a_penetration_and_beyond_the_rim_is_not() {
        let (mut q, facets) = surface(&[0.0]);
        q.extend([0.21, -0.02, 0.13]);
        let mut c = contact(&q, facets, vec![25]);
        let mut f = vec![0.0; q.len()];
        assert!(matches!(c.add_forces(&q, &mut f), Err(Fault::FacetPenetration { point: 25, .. })));
        // Under an inner vertex (0.2, 0, 0.2).
        q[75..78].copy_from_slice(&[0.2, -0.01, 0.2]);
        assert!(matches!(c.add_forces(&q, &mut f), Err(Fault::FacetPenetration { point: 25, .. })));
        // Beside the wall, beyond its rim x = 0, below the top: no side test, pushed away.
        q[75..78].copy_from_slice(&[-0.05, -0.01, 0.2]);
        f.fill(0.0);
        let s = c.add_forces(&q, &mut f).unwrap();
        assert_eq!(s.active, 1);
        assert!(s.force_on_body[0] < 0.0);
        // Above a face: the face's normal, the reaction on its three corners.
        q[75..78].copy_from_slice(&[0.13, 0.05, 0.12]);
        f.fill(0.0);
        let s = c.add_forces(&q, &mut f).unwrap();
        let fy = s.force_on_body[1];
        assert!(fy > 0.0 && s.force_on_body[0].abs() < 1e-12 * fy && s.force_on_body[2].abs() < 1e-12 * fy);
        assert_eq!((0..25).filter(|&i| f[3 * i + 1] != 0.0).count(), 3);
        assert!((0..25).all(|i| f[3 * i].abs() < 1e-12 * fy && f[3 * i + 2].abs() < 1e-12 * fy));
        // Out of range: nothing.
        q[75..78].copy_from_slice(&[0.13, 0.2, 0.12]);
        f.fill(0.0);
        assert_eq!(c.add_forces(&q, &mut f).unwrap().active, 0);
        assert!(f.iter().all(|&v| v == 0.0));
    }
}
