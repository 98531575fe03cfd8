//! Geometry only: where the mass points are and which pairs are joined by springs.
//!
//! Builders return a [`Lattice`]: points, bonds with their natural lengths, and the
//! named point sets the scenes need (the boundary loop of a disk; the top chain and the
//! side columns of a wall). Spring constants are not stored here: a bond carries a
//! [`BondClass`] and the scene maps classes to spring laws.
//!
//! # Builders
//! - [`triangular_disk`]: triangular lattice clipped to a disk (model A, Ch. 2.1.1, 3.2).
//! - [`square_rect`]: square lattice with both diagonals, a wall with its top at `y = 0` (Ch. 3.2, App. C).
//! - [`random_disk`], [`random_disk_with`], [`random_rect`], [`random_band`],
//!   [`delaunay_lattice`]: random lattices joined by Delaunay triangulation (Ch. 1.3, 4.1, 5.1).
//! - [`mixed_disk`]: regular interior, random exterior layer (Ch. 4.1, Fig. 4.4).
//! - [`fcc_sphere`]: face-centred cubic sphere with nearest-neighbour springs (3D, `Lattice<3>`).
//! - [`random_ball`]: random points in a ball joined by 3D Delaunay tetrahedra (`Lattice<3>`).
//! - [`roughen`]: Gaussian surface roughness with natural lengths from the displaced positions.
//!
//! Every builder validates its parameters and returns [`LatticeError::Invalid`] naming the
//! parameter. [`Lattice`] also has [`Lattice::renumber_for_locality`] (Hilbert order),
//! [`Lattice::translate`], [`Lattice::rotate`] and [`Lattice::validate`].

use thiserror::Error;

pub mod fcc;
mod mesh;
mod mesh3;
pub mod mixed;
mod ops;
pub mod random;
pub mod random3;
pub mod roughness;
pub mod slab3;
pub mod square;
pub mod triangular;

pub use fcc::{fcc_bar, fcc_sphere, FccConstants};
pub use mixed::{default_exterior_width, mixed_disk, Interior};
pub use random::{
    delaunay_lattice, random_band, random_disk, random_disk_with, random_rect, random_rect_hull, random_rect_with,
    DiskOptions, RectSurface, Sampling,
};
pub use random3::{bond_slivers, cell_quality, random_ball, random_bar3, BallOptions, SliverBonds, SliverCensus};
pub use roughness::{roughen, Roughness, RoughnessDraw, RoughnessMode};
pub use slab3::{random_slab, roughen3, Roughened, Slab3};
pub use square::square_rect;
pub use triangular::triangular_disk;

/// Which spring law a bond gets; the scene maps each class to constants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum BondClass {
    /// Nearest-neighbour bond of a regular lattice, or any bond of a random lattice.
    Nearest,
    /// Next-nearest-neighbour (diagonal) bond of a square lattice (k2 of App. C).
    NextNearest,
}

/// One spring between points `i < j`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bond {
    /// First end (always the smaller index).
    pub i: u32,
    /// Second end.
    pub j: u32,
    /// Natural length, in the lattice's length unit.
    pub rest: f64,
    /// Spring-law class.
    pub class: BondClass,
}

/// The spatial dimension of a lattice: `Dim<2>` (the dissertation's disks and walls) or
/// `Dim<3>` (spheres and slabs). [`Space`] gives each its cell and boundary-facet types.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dim<const D: usize>;

/// What depends on the dimension besides the coordinate count: the simplex that tiles the
/// body (its cell) and the simplex that bounds it (its facet).
pub trait Space {
    /// Cell: a triangle `[u32; 3]` in 2D, a tetrahedron `[u32; 4]` in 3D.
    type Cell: Copy + std::fmt::Debug + PartialEq + Send + Sync + AsRef<[u32]> + 'static;
    /// Boundary facet: an edge `[u32; 2]` in 2D, a triangle `[u32; 3]` in 3D.
    type Facet: Copy + std::fmt::Debug + PartialEq + Send + Sync + AsRef<[u32]> + 'static;
}

impl Space for Dim<2> {
    type Cell = [u32; 3];
    type Facet = [u32; 2];
}

impl Space for Dim<3> {
    type Cell = [u32; 4];
    type Facet = [u32; 3];
}

/// The cell type of dimension `D` (triangle, tetrahedron).
pub type Cell<const D: usize> = <Dim<D> as Space>::Cell;
/// The boundary-facet type of dimension `D` (edge, triangle).
pub type Facet<const D: usize> = <Dim<D> as Space>::Facet;

/// A point–spring network in `D` dimensions (2 unless said otherwise: every 2D builder and
/// scene uses `Lattice`, i.e. `Lattice<2>`).
#[derive(Clone, Debug, Default)]
pub struct Lattice<const D: usize = 2>
where
    Dim<D>: Space,
{
    /// Positions, in the length unit the builder was given (the crate uses R = 1).
    pub points: Vec<[f64; D]>,
    /// Springs; each unordered pair appears once, with `i < j`.
    pub bonds: Vec<Bond>,
    /// Cells of the network: triangles in 2D, tetrahedra in 3D, each positively oriented at
    /// build time (counter-clockwise; positive volume), used to detect inverted cells, i.e.
    /// plastic rearrangement or folding. They tile the body: every point is a corner of at
    /// least one. In 2D `points − (triangle edges) + triangles = 1`, and a square cell is
    /// split along one diagonal only, although both are bonded.
    pub cells: Vec<Cell<D>>,
    /// 3D: the boundary facets (the triangles used by a single tetrahedron), each oriented
    /// with its normal pointing out of the body. 2D lattices leave it empty and give the
    /// boundary as the loop `boundary`.
    pub facets: Vec<Facet<D>>,
    /// 2D: the outer boundary as a closed loop, counter-clockwise (empty if not computed);
    /// the first point is not repeated at the end. It is the loop of triangle edges used by a
    /// single triangle, so consecutive entries are bonded. Each builder documents where the
    /// loop starts. 3D: the points on the boundary facets, ascending.
    pub boundary: Vec<u32>,
    /// Rectangles: the top surface chain, ordered by increasing x; consecutive entries are
    /// bonded. 3D bars: the points of the end face at the largest z, ascending.
    pub top: Vec<u32>,
    /// Rectangles: bottom row, ordered by increasing x. 3D bars: the end face at z = 0.
    pub bottom: Vec<u32>,
    /// Rectangles: left column, ordered by increasing y.
    pub left: Vec<u32>,
    /// Rectangles: right column, ordered by increasing y.
    pub right: Vec<u32>,
    /// Nominal spacing: the lattice constant of a regular lattice, the mean natural bond length of a random one.
    pub spacing: f64,
}

/// Why a lattice could not be built. Every variant names the offending parameter.
#[derive(Debug, Error, PartialEq)]
pub enum LatticeError {
    /// A parameter is outside its physical range.
    #[error("invalid lattice parameter `{name}` = {value}: {reason}")]
    Invalid {
        /// Parameter name, as in the builder's signature.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// The triangulation could not be built (e.g. all points collinear, duplicates).
    #[error("Delaunay triangulation failed: {0}")]
    Triangulation(String),
}
