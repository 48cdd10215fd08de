//! The tank's inner cross-section and what stands in it: a rectangle, a chamfered section or any
//! simple polygon ([`SectionShape`]), with baffles and obstacles inside ([`Internal`]).
//!
//! Everything is in the tank frame (x along the bottom, z up) inside the box
//! [0, tank.length] x [0, tank.height]. [`Outline`] resolves a shape into the polygons the
//! models work with: the section counter-clockwise, each internal solid clockwise, so that the
//! liquid is always on the left of an edge and an edge's right-hand normal points into the wall.
//!
//! Text grammar (the `tank.shape` and `tank.internals` parameters, and the scene file):
//! - shape: `rectangle`; `chamfered LOWER UPPER` (45-degree chamfers at the bottom and top
//!   corners, given by their legs in metres; `chamfered LX LZ UX UZ` gives each leg); `polygon
//!   X Z, X Z, ...` (vertices in order, either sense, spanning the tank's box).
//! - internals, separated by `;`: `baffle X1 Z1 X2 Z2 THICKNESS` (a plate centred on the line
//!   from one point to the other); `obstacle X Z, X Z, ...` (a solid polygon).

use super::{SceneError, Vec2, err};
use std::fmt;

/// The inner cross-section.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum SectionShape {
    /// The box itself.
    #[default]
    Rectangle,
    /// The box with its bottom corners cut by legs `lower` (along x, along z) and its top
    /// corners by legs `upper` \[m\], as in an LNG membrane tank.
    Chamfered {
        lower: (f64, f64),
        upper: (f64, f64),
    },
    /// Any simple polygon spanning the box, vertices in order.
    Polygon(Vec<Vec2>),
}

/// A solid inside the tank, fixed to it, with liquid around it.
#[derive(Clone, Debug, PartialEq)]
pub enum Internal {
    /// A plate of `thickness` centred on the line from `from` to `to` \[m\].
    Baffle {
        from: Vec2,
        to: Vec2,
        thickness: f64,
    },
    /// A solid polygon, vertices in order.
    Obstacle(Vec<Vec2>),
}

/// The tank's cross-section and its internals.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TankGeometry {
    pub shape: SectionShape,
    pub internals: Vec<Internal>,
}

/// One straight piece of wall: the liquid lies on its left, `normal` points into the wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub a: Vec2,
    pub b: Vec2,
    /// Unit normal from the liquid into the wall.
    pub normal: Vec2,
    /// 0 for the tank's own walls, k for internal k (1-based).
    pub body: usize,
}

impl Edge {
    pub fn length(&self) -> f64 {
        (self.b - self.a).norm()
    }

    /// Unit vector from `a` to `b`.
    pub fn tangent(&self) -> Vec2 {
        (self.b - self.a) / self.length()
    }

    /// Distance along the edge of the foot of `q` from `a`, and the signed distance of `q`
    /// behind the wall surface (positive inside the wall).
    pub fn local(&self, q: Vec2) -> (f64, f64) {
        let d = q - self.a;
        (d.dot(&self.tangent()), d.dot(&self.normal))
    }

    /// Distance from `q` to the edge (segment).
    pub fn distance(&self, q: Vec2) -> f64 {
        let (t, n) = self.local(q);
        let len = self.length();
        if t < 0.0 {
            (q - self.a).norm()
        } else if t > len {
            (q - self.b).norm()
        } else {
            n.abs()
        }
    }
}

/// A geometry resolved for a tank of a given box: polygons and edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The section, counter-clockwise.
    pub section: Vec<Vec2>,
    /// Each internal solid, clockwise (the liquid around it on the left of its edges).
    pub solids: Vec<Vec<Vec2>>,
    pub edges: Vec<Edge>,
}

/// Twice the signed area of a polygon (positive counter-clockwise).
fn twice_area(poly: &[Vec2]) -> f64 {
    (0..poly.len())
        .map(|i| {
            let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
            p.x * q.y - q.x * p.y
        })
        .sum()
}

/// Area and centroid of a simple polygon (either sense); area 0 gives the origin.
pub fn area_and_centroid(poly: &[Vec2]) -> (f64, Vec2) {
    let a2 = twice_area(poly);
    if a2 == 0.0 {
        return (0.0, Vec2::zeros());
    }
    let mut c = Vec2::zeros();
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        c += (p + q) * (p.x * q.y - q.x * p.y);
    }
    (0.5 * a2.abs(), c / (3.0 * a2))
}

/// The part of a polygon where n . x <= c (Sutherland-Hodgman against one half-plane; a
/// non-convex polygon may come back with edges along the cut, which keep its area and centroid
/// right).
pub fn clip_half_plane(poly: &[Vec2], n: Vec2, c: f64) -> Vec<Vec2> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (dp, dq) = (n.dot(&p) - c, n.dot(&q) - c);
        if dp <= 0.0 {
            out.push(p);
        }
        if (dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0) {
            out.push(p + (q - p) * (dp / (dp - dq)));
        }
    }
    out
}

/// Whether the open segments p1-p2 and q1-q2 cross at a point inside both.
fn segments_cross(p1: Vec2, p2: Vec2, q1: Vec2, q2: Vec2) -> bool {
    let cross = |o: Vec2, a: Vec2, b: Vec2| (a - o).perp(&(b - o));
    let (d1, d2) = (cross(q1, q2, p1), cross(q1, q2, p2));
    let (d3, d4) = (cross(p1, p2, q1), cross(p1, p2, q2));
    let scale = (p2 - p1).norm() * (q2 - q1).norm() * 1e-12;
    ((d1 > scale && d2 < -scale) || (d1 < -scale && d2 > scale))
        && ((d3 > scale && d4 < -scale) || (d3 < -scale && d4 > scale))
}

/// Whether `q` lies inside a polygon (crossing number; a point on an edge may go either way).
pub fn contains(poly: &[Vec2], q: Vec2) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// Checks that a polygon is simple (at least 3 distinct vertices, no two edges crossing, an
/// area) and returns it counter-clockwise.
fn simple_ccw(name: &str, poly: &[Vec2]) -> Result<Vec<Vec2>, SceneError> {
    if poly.len() < 3 {
        return Err(err(
            name,
            format!("a polygon needs at least 3 vertices, got {}", poly.len()),
        ));
    }
    if poly.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(err(name, "vertex coordinates must be finite numbers"));
    }
    let n = poly.len();
    let size = poly.iter().map(|p| p.amax()).fold(0.0, f64::max).max(1e-9);
    for i in 0..n {
        if (poly[(i + 1) % n] - poly[i]).norm() <= 1e-9 * size {
            return Err(err(
                name,
                format!("vertices {} and {} coincide", i + 1, (i + 1) % n + 1),
            ));
        }
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (p1, p2) = (poly[i], poly[(i + 1) % n]);
            let (q1, q2) = (poly[j], poly[(j + 1) % n]);
            if segments_cross(p1, p2, q1, q2) {
                return Err(err(
                    name,
                    format!(
                        "is not a simple polygon: edge {}-{} crosses edge {}-{}",
                        i + 1,
                        (i + 1) % n + 1,
                        j + 1,
                        (j + 1) % n + 1
                    ),
                ));
            }
        }
    }
    let a2 = twice_area(poly);
    if a2.abs() <= 1e-12 * size * size {
        return Err(err(name, "the polygon has no area"));
    }
    let mut v = poly.to_vec();
    if a2 < 0.0 {
        v.reverse();
    }
    Ok(v)
}

impl Internal {
    /// The solid's outline, in no particular sense.
    pub fn polygon(&self) -> Vec<Vec2> {
        match self {
            Internal::Baffle {
                from,
                to,
                thickness,
            } => {
                let d = to - from;
                let half = Vec2::new(-d.y, d.x) * (0.5 * thickness / d.norm());
                vec![from - half, to - half, to + half, from + half]
            }
            Internal::Obstacle(v) => v.clone(),
        }
    }

    /// Its smallest width \[m\]: a baffle's thickness; for an obstacle, the least over its
    /// edges of how far its vertices reach from that edge's line (its width for a convex one).
    pub fn thinnest(&self) -> f64 {
        match self {
            Internal::Baffle { thickness, .. } => *thickness,
            Internal::Obstacle(v) => (0..v.len())
                .map(|i| {
                    let (a, b) = (v[i], v[(i + 1) % v.len()]);
                    let t = (b - a).normalize();
                    v.iter().map(|p| (p - a).perp(&t).abs()).fold(0.0, f64::max)
                })
                .fold(f64::INFINITY, f64::min),
        }
    }
}

impl TankGeometry {
    /// The empty rectangle, which every model takes.
    pub fn is_rectangle(&self) -> bool {
        self.shape == SectionShape::Rectangle && self.internals.is_empty()
    }

    /// The section's vertices for a box of `length` x `height`, counter-clockwise from the
    /// origin side (not checked).
    fn section_vertices(&self, length: f64, height: f64) -> Vec<Vec2> {
        let v = Vec2::new;
        match &self.shape {
            SectionShape::Rectangle => vec![
                v(0.0, 0.0),
                v(length, 0.0),
                v(length, height),
                v(0.0, height),
            ],
            SectionShape::Chamfered {
                lower: (lx, lz),
                upper: (ux, uz),
            } => {
                let mut p = Vec::with_capacity(8);
                let mut corner = |a: Vec2, b: Vec2| {
                    p.push(a);
                    if (a - b).norm() > 0.0 {
                        p.push(b);
                    }
                };
                corner(v(*lx, 0.0), v(length - lx, 0.0));
                corner(v(length, *lz), v(length, height - uz));
                corner(v(length - ux, height), v(*ux, height));
                corner(v(0.0, height - uz), v(0.0, *lz));
                p.dedup_by(|a, b| (*a - *b).norm() == 0.0);
                if p.len() > 1 && p[0] == p[p.len() - 1] {
                    p.pop();
                }
                p
            }
            SectionShape::Polygon(vs) => vs.clone(),
        }
    }

    /// Checks the geometry against the tank's box and resolves it. Errors name `tank.shape` or
    /// `tank.internals` and say what is wrong.
    pub fn outline(&self, length: f64, height: f64) -> Result<Outline, SceneError> {
        const SHAPE: &str = "tank.shape";
        const INTERNALS: &str = "tank.internals";
        let tol = 1e-9 * length.max(height);
        if let SectionShape::Chamfered {
            lower: (lx, lz),
            upper: (ux, uz),
        } = self.shape
        {
            let legs = [lx, lz, ux, uz];
            if legs.iter().any(|l| !(l.is_finite() && *l >= 0.0)) {
                return Err(err(SHAPE, "chamfer legs must be finite numbers >= 0"));
            }
            if 2.0 * lx.max(ux) >= length {
                return Err(err(
                    SHAPE,
                    format!(
                        "chamfers of {} m along x do not fit tank.length {length} m twice",
                        lx.max(ux)
                    ),
                ));
            }
            if lz + uz >= height {
                return Err(err(
                    SHAPE,
                    format!(
                        "chamfers of {lz} m and {uz} m along z leave no side wall in tank.height {height} m"
                    ),
                ));
            }
        }
        let section = simple_ccw(SHAPE, &self.section_vertices(length, height))?;
        let (lo, hi) = section.iter().fold(
            (Vec2::repeat(f64::MAX), Vec2::repeat(f64::MIN)),
            |(lo, hi), p| (lo.inf(p), hi.sup(p)),
        );
        if (lo - Vec2::zeros()).amax() > tol || (hi - Vec2::new(length, height)).amax() > tol {
            return Err(err(
                SHAPE,
                format!(
                    "the section spans x {}..{} and z {}..{}: it must span the tank's box, x 0..tank.length = {length} and z 0..tank.height = {height}",
                    lo.x, hi.x, lo.y, hi.y
                ),
            ));
        }
        let mut solids: Vec<Vec<Vec2>> = Vec::with_capacity(self.internals.len());
        for (k, internal) in self.internals.iter().enumerate() {
            let name = format!("{INTERNALS} (item {})", k + 1);
            if let Internal::Baffle {
                from,
                to,
                thickness,
            } = internal
            {
                if !(thickness.is_finite() && *thickness > 0.0) {
                    return Err(err(
                        name,
                        format!("a baffle's thickness must be > 0, got {thickness}"),
                    ));
                }
                if (to - from).norm() <= tol || !(to - from).norm().is_finite() {
                    return Err(err(name, "a baffle's two end points coincide"));
                }
            }
            let mut solid = simple_ccw(&name, &internal.polygon())?;
            for p in &solid {
                let on_wall =
                    section_edges(&section).any(|(a, b)| Edge::distance(&edge(a, b, 0), *p) <= tol);
                if !(on_wall || contains(&section, *p)) {
                    return Err(err(
                        name,
                        format!(
                            "its corner ({}, {}) lies outside the tank's section",
                            p.x, p.y
                        ),
                    ));
                }
            }
            let crosses = |other: &[Vec2]| {
                section_edges(&solid)
                    .any(|(a, b)| section_edges(other).any(|(c, d)| segments_cross(a, b, c, d)))
            };
            if crosses(&section) {
                return Err(err(name, "it crosses the tank's wall"));
            }
            for (j, other) in solids.iter().enumerate() {
                let inside = solid.iter().any(|p| contains(other, *p))
                    || other.iter().any(|p| contains(&solid, *p));
                if crosses(other) || inside {
                    return Err(err(name, format!("it overlaps item {}", j + 1)));
                }
            }
            solid.reverse();
            solids.push(solid);
        }
        let mut edges: Vec<Edge> = section_edges(&section)
            .map(|(a, b)| edge(a, b, 0))
            .collect();
        // An internal's edge along the tank's wall (a bottom-mounted baffle's foot) is no face.
        let on_wall = |p: Vec2| edges.iter().any(|e| e.distance(p) <= tol);
        let faces: Vec<Edge> = solids
            .iter()
            .enumerate()
            .flat_map(|(k, solid)| section_edges(solid).map(move |(a, b)| edge(a, b, k + 1)))
            .filter(|e| !on_wall((e.a + e.b) * 0.5))
            .collect();
        edges.extend(faces);
        Ok(Outline {
            section,
            solids,
            edges,
        })
    }
}

fn section_edges(poly: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    (0..poly.len()).map(|i| (poly[i], poly[(i + 1) % poly.len()]))
}

/// The edge from `a` to `b` with the liquid on its left.
fn edge(a: Vec2, b: Vec2, body: usize) -> Edge {
    let t = (b - a).normalize();
    Edge {
        a,
        b,
        normal: Vec2::new(t.y, -t.x),
        body,
    }
}

impl Outline {
    /// Whether a tank-frame point lies in the liquid's space (inside the section, outside
    /// every internal).
    pub fn in_domain(&self, q: Vec2) -> bool {
        contains(&self.section, q) && !self.solids.iter().any(|s| contains(s, q))
    }

    /// The edge nearest to `q` and its distance. Where two edges are as near (a point off a
    /// corner, within rounding), the more nearly horizontal one: the choice does not depend on
    /// the order of the edges, so a shape symmetric about a vertical line keeps its symmetry.
    pub fn nearest_edge(&self, q: Vec2) -> (usize, f64) {
        let tie = 1e-9 * self.edges.iter().map(|e| e.length()).fold(0.0, f64::max);
        self.edges
            .iter()
            .enumerate()
            .map(|(k, e)| (k, e.distance(q)))
            .fold((0, f64::INFINITY), |a, b| {
                let flatter = self.edges[b.0].normal.y.abs() > self.edges[a.0].normal.y.abs();
                if b.1 < a.1 - tie || (b.1 <= a.1 + tie && flatter) {
                    b
                } else {
                    a
                }
            })
    }

    /// The edge a wall point lies on (within `tol`), the first one at a corner.
    pub fn edge_at(&self, q: Vec2, tol: f64) -> Option<usize> {
        self.edges.iter().position(|e| e.distance(q) <= tol)
    }

    /// Area of the liquid's space below `n . x <= c` (n a unit vector) and its centroid.
    pub fn area_below(&self, n: Vec2, c: f64) -> (f64, Vec2) {
        let (a, ca) = area_and_centroid(&clip_half_plane(&self.section, n, c));
        let (mut area, mut moment) = (a, ca * a);
        for s in &self.solids {
            let (b, cb) = area_and_centroid(&clip_half_plane(s, n, c));
            area -= b;
            moment -= cb * b;
        }
        (area, if area > 0.0 { moment / area } else { ca })
    }

    /// The lowest z of the liquid's space on the vertical line at `x` (the section's bottom
    /// there), None if the line misses the section.
    pub fn bottom_at(&self, x: f64) -> Option<f64> {
        vertical_chord(&self.section, x).map(|(lo, _)| lo)
    }
}

impl Outline {
    /// The level a liquid column of `thickness` reaches on the vertical line at `x`: from the
    /// section's bottom there, stepping over each internal the line crosses below it.
    pub fn level_above(&self, x: f64, thickness: f64) -> f64 {
        let mut level = self.bottom_at(x).unwrap_or(0.0) + thickness;
        let mut chords: Vec<(f64, f64)> = self
            .solids
            .iter()
            .filter_map(|s| vertical_chord(s, x))
            .collect();
        chords.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (lo, hi) in chords {
            if lo < level {
                level += hi - lo;
            }
        }
        level
    }
}

/// The lowest and highest z where the vertical line at `x` meets a polygon, if it does.
fn vertical_chord(poly: &[Vec2], x: f64) -> Option<(f64, f64)> {
    section_edges(poly)
        .filter_map(|(a, b)| {
            let (lo, hi) = (a.x.min(b.x), a.x.max(b.x));
            (x >= lo && x <= hi && hi > lo).then(|| a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x))
        })
        .fold(None, |acc: Option<(f64, f64)>, z| {
            Some(acc.map_or((z, z), |(l, h)| (l.min(z), h.max(z))))
        })
}

/// Parses the list of numbers in `text` (separated by spaces or commas).
fn numbers(name: &str, text: &str) -> Result<Vec<f64>, SceneError> {
    text.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<f64>()
                .map_err(|_| err(name, format!("\"{s}\" is not a number")))
        })
        .collect()
}

fn points(name: &str, text: &str) -> Result<Vec<Vec2>, SceneError> {
    let v = numbers(name, text)?;
    if v.len() % 2 != 0 {
        return Err(err(
            name,
            format!("vertices come as x z pairs, got {} numbers", v.len()),
        ));
    }
    Ok(v.chunks(2).map(|c| Vec2::new(c[0], c[1])).collect())
}

/// Splits "keyword rest" and lower-cases the keyword.
fn keyword(text: &str) -> (String, &str) {
    let t = text.trim();
    let end = t.find(char::is_whitespace).unwrap_or(t.len());
    (t[..end].to_ascii_lowercase(), t[end..].trim())
}

impl SectionShape {
    /// Reads the `tank.shape` grammar (module docs); the empty text is the rectangle.
    pub fn parse(text: &str) -> Result<Self, SceneError> {
        const NAME: &str = "tank.shape";
        let (word, rest) = keyword(text);
        match word.as_str() {
            "" | "rectangle" if rest.is_empty() => Ok(SectionShape::Rectangle),
            "chamfered" => match numbers(NAME, rest)?.as_slice() {
                &[l, u] => Ok(SectionShape::Chamfered {
                    lower: (l, l),
                    upper: (u, u),
                }),
                &[lx, lz, ux, uz] => Ok(SectionShape::Chamfered {
                    lower: (lx, lz),
                    upper: (ux, uz),
                }),
                other => Err(err(
                    NAME,
                    format!(
                        "chamfered takes LOWER UPPER or LX LZ UX UZ (metres), got {} numbers",
                        other.len()
                    ),
                )),
            },
            "polygon" => Ok(SectionShape::Polygon(points(NAME, rest)?)),
            _ => Err(err(
                NAME,
                format!(
                    "\"{}\" is not a shape: use rectangle, chamfered LOWER UPPER, or polygon X Z, X Z, ...",
                    text.trim()
                ),
            )),
        }
    }
}

impl Internal {
    /// Reads the `tank.internals` grammar (module docs); the empty text is none.
    pub fn parse_list(text: &str) -> Result<Vec<Self>, SceneError> {
        const NAME: &str = "tank.internals";
        text.split(';')
            .filter(|item| !item.trim().is_empty())
            .enumerate()
            .map(|(k, item)| {
                let name = format!("{NAME} (item {})", k + 1);
                let (word, rest) = keyword(item);
                match word.as_str() {
                    "baffle" => match numbers(&name, rest)?.as_slice() {
                        &[x1, z1, x2, z2, t] => Ok(Internal::Baffle {
                            from: Vec2::new(x1, z1),
                            to: Vec2::new(x2, z2),
                            thickness: t,
                        }),
                        other => Err(err(
                            name,
                            format!(
                                "baffle takes X1 Z1 X2 Z2 THICKNESS, got {} numbers",
                                other.len()
                            ),
                        )),
                    },
                    "obstacle" => Ok(Internal::Obstacle(points(&name, rest)?)),
                    _ => Err(err(
                        name,
                        format!(
                            "\"{}\" is not an internal: use baffle X1 Z1 X2 Z2 THICKNESS or obstacle X Z, X Z, ...",
                            item.trim()
                        ),
                    )),
                }
            })
            .collect()
    }
}

fn write_points(f: &mut fmt::Formatter<'_>, v: &[Vec2]) -> fmt::Result {
    for (k, p) in v.iter().enumerate() {
        write!(f, "{}{} {}", if k > 0 { ", " } else { " " }, p.x, p.y)?;
    }
    Ok(())
}

impl fmt::Display for SectionShape {
    /// The canonical text of the shape, which [`SectionShape::parse`] reads back.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SectionShape::Rectangle => write!(f, "rectangle"),
            SectionShape::Chamfered { lower, upper }
                if lower.0 == lower.1 && upper.0 == upper.1 =>
            {
                write!(f, "chamfered {} {}", lower.0, upper.0)
            }
            SectionShape::Chamfered { lower, upper } => {
                write!(
                    f,
                    "chamfered {} {} {} {}",
                    lower.0, lower.1, upper.0, upper.1
                )
            }
            SectionShape::Polygon(v) => {
                write!(f, "polygon")?;
                write_points(f, v)
            }
        }
    }
}

impl fmt::Display for Internal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Internal::Baffle {
                from,
                to,
                thickness,
            } => write!(
                f,
                "baffle {} {} {} {} {}",
                from.x, from.y, to.x, to.y, thickness
            ),
            Internal::Obstacle(v) => {
                write!(f, "obstacle")?;
                write_points(f, v)
            }
        }
    }
}

/// The canonical `tank.internals` text of a list.
pub fn internals_text(internals: &[Internal]) -> String {
    internals
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}

impl TankGeometry {
    /// The numbers that identify the geometry (for saved states): a shape code, its numbers,
    /// then each internal's.
    pub fn identity(&self) -> Vec<f64> {
        let mut v = Vec::new();
        match &self.shape {
            SectionShape::Rectangle => v.push(0.0),
            SectionShape::Chamfered { lower, upper } => {
                v.extend([1.0, lower.0, lower.1, upper.0, upper.1])
            }
            SectionShape::Polygon(p) => {
                v.extend([2.0, p.len() as f64]);
                v.extend(p.iter().flat_map(|q| [q.x, q.y]));
            }
        }
        for i in &self.internals {
            let p = i.polygon();
            v.push(p.len() as f64);
            v.extend(p.iter().flat_map(|q| [q.x, q.y]));
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lng() -> TankGeometry {
        TankGeometry {
            shape: SectionShape::parse("chamfered 0.15 0.2").unwrap(),
            internals: vec![],
        }
    }

    #[test]
    fn a_chamfered_section_is_an_octagon_with_the_right_area() {
        let o = lng().outline(1.0, 0.7).unwrap();
        assert_eq!(o.section.len(), 8);
        let (area, _) = area_and_centroid(&o.section);
        let cut = 2.0 * 0.5 * 0.15 * 0.15 + 2.0 * 0.5 * 0.2 * 0.2;
        assert!((area - (0.7 - cut)).abs() < 1e-12, "{area}");
        // 30 % of the height filled: the box's 0.21 m of depth less the two lower chamfers.
        let (a, c) = o.area_below(Vec2::new(0.0, 1.0), 0.21);
        assert!((a - (0.21 - 0.15 * 0.15)).abs() < 1e-12, "{a}");
        assert!((c.x - 0.5).abs() < 1e-12);
        // The liquid lies left of every edge: the normals point out of the section.
        for e in &o.edges {
            let mid = (e.a + e.b) * 0.5;
            assert!(o.in_domain(mid - e.normal * 1e-6) && !o.in_domain(mid + e.normal * 1e-6));
        }
        assert!((o.bottom_at(0.05).unwrap() - 0.1).abs() < 1e-12);
        // A column of 0.1 m over the chamfer stands on it.
        assert!((o.level_above(0.05, 0.1) - 0.2).abs() < 1e-12);
        assert_eq!(o.bottom_at(0.5), Some(0.0));
    }

    #[test]
    fn internals_have_their_liquid_outside() {
        let g = TankGeometry {
            shape: SectionShape::Rectangle,
            internals: Internal::parse_list(
                "baffle 0.5 0 0.5 0.15 0.02; obstacle 0.2 0.3, 0.3 0.3, 0.25 0.4",
            )
            .unwrap(),
        };
        let o = g.outline(1.0, 0.6).unwrap();
        assert_eq!(o.edges.len(), 4 + 3 + 3);
        assert!(!o.in_domain(Vec2::new(0.5, 0.1)));
        assert!(o.in_domain(Vec2::new(0.52, 0.1)));
        assert!(!o.in_domain(Vec2::new(0.25, 0.33)));
        for e in &o.edges {
            let mid = e.a + (e.b - e.a) * 0.3;
            let (inside, behind) = (mid - e.normal * 1e-6, mid + e.normal * 1e-6);
            assert!(o.in_domain(inside), "{e:?}");
            if e.body > 0 {
                assert!(!o.in_domain(behind), "{e:?}");
            }
        }
        assert!((g.internals[0].thinnest() - 0.02).abs() < 1e-12);
        // Over the baffle a 0.15 m column stands on its top; over the obstacle it steps over it.
        assert!((o.level_above(0.5, 0.15) - 0.3).abs() < 1e-12);
        assert!((o.level_above(0.25, 0.35) - 0.45).abs() < 1e-12);
        assert!((o.level_above(0.25, 0.2) - 0.2).abs() < 1e-12);
        let (a, _) = o.area_below(Vec2::new(0.0, 1.0), 0.3);
        assert!((a - (0.3 - 0.02 * 0.15)).abs() < 1e-12);
    }

    #[test]
    fn the_text_reads_back_and_bad_shapes_name_the_fault() {
        for text in [
            "chamfered 0.15 0.2",
            "chamfered 0.1 0.2 0.3 0.05",
            "polygon 0 0, 1 0, 1 0.6, 0 0.6",
        ] {
            let s = SectionShape::parse(text).unwrap();
            assert_eq!(s.to_string(), text);
        }
        let list = "baffle 0.5 0 0.5 0.15 0.02; obstacle 0.2 0.3, 0.3 0.3, 0.25 0.4";
        assert_eq!(internals_text(&Internal::parse_list(list).unwrap()), list);
        let fault = |shape: &str, internals: &str| {
            let g = TankGeometry {
                shape: SectionShape::parse(shape)?,
                internals: Internal::parse_list(internals)?,
            };
            g.outline(1.0, 0.6).map(|_| ())
        };
        let says = |shape: &str, internals: &str, parameter: &str, words: &str| {
            let e = fault(shape, internals).unwrap_err();
            assert_eq!(e.parameter.split(' ').next(), Some(parameter), "{e}");
            assert!(e.message.contains(words), "{e}");
        };
        says("triangle", "", "tank.shape", "not a shape");
        says("polygon 0 0, 1 0.6, 1 0, 0 0.6", "", "tank.shape", "simple");
        says("polygon 0 0, 1 0, 1 0.6, 0", "", "tank.shape", "pairs");
        says(
            "polygon 0 0, 0.9 0, 0.9 0.6, 0 0.6",
            "",
            "tank.shape",
            "span",
        );
        says("chamfered 0.6 0.1", "", "tank.shape", "fit");
        says("chamfered 0.3 0.3", "", "tank.shape", "side wall");
        says("", "baffle 0.5 0 0.5 0.15 0", "tank.internals", "thickness");
        says(
            "",
            "baffle 0.5 -0.1 0.5 0.15 0.02",
            "tank.internals",
            "outside",
        );
        says(
            "chamfered 0.15 0.2",
            "baffle 0.05 0.01 0.05 0.3 0.02",
            "tank.internals",
            "outside",
        );
        says(
            "",
            "baffle 0.5 0 0.5 0.3 0.02; baffle 0.4 0.2 0.6 0.2 0.02",
            "tank.internals",
            "overlaps",
        );
        says("", "plate 1 2", "tank.internals", "not an internal");
        fault("", "").unwrap();
    }
}
