//! Tilings 25 to 27: Penrose tilings, centred on the origin. A point is
//! brought into one tenth of the plane by the tiling's five-fold mirror
//! symmetry, scaled into the central patch, and then followed down through
//! the tiles' subdivisions (each step magnifies by the golden ratio) until
//! the subdivision depth is used up; the tile reached gives the value.

const EPSILON: f64 = 1e-10;
/// Keeps each tile kind's range clear of the next kind's.
const GAP: f64 = 1e-6;

const SIN18: f64 = 0.30901699437494745;
const SIN36: f64 = 0.5877852522924731;
const SIN54: f64 = 0.8090169943749475;
const SIN72: f64 = 0.9510565162951535;
const SIN108: f64 = SIN72;
const SIN144: f64 = SIN36;
const SIN162: f64 = SIN18;
const COS18: f64 = SIN72;
const COS36: f64 = SIN54;
const COS72: f64 = SIN18;
const COS108: f64 = -COS72;
const COS144: f64 = -COS36;
const COS162: f64 = -COS18;
const TAN18: f64 = 0.32491969623290634;
const TAN36: f64 = 0.7265425280053609;
const TAN54: f64 = 1.3763819204711736;
const TAN72: f64 = 3.0776835371752536;
const TAN108: f64 = -TAN72;
const TAN126: f64 = -TAN54;
const TAN144: f64 = -TAN36;
const TAN162: f64 = -TAN18;
const PHI: f64 = 1.618033988749895;
const INVPHI: f64 = 0.6180339887498949;
const SQRPHI: f64 = 2.618033988749895;
const INVSQRPHI: f64 = 0.38196601125010515;

/// Line-distance scales POV-Ray picked by eye for the bevel widths.
const KITE_SCALE: f64 = 4.46;
const RHOMB_SCALE: f64 = 5.55;

/// Folds `(x, z)` into the wedge `|angle| ≤ 36°` around +x by the five-fold
/// rotations and the mirror in the x axis; `r` is the point's distance
/// from the origin.
fn fold_to_wedge(x: &mut f64, z: &mut f64, r: f64) {
    *z = z.abs();
    if *x < r * COS36 {
        let (sin, cos) = if *x < r * COS108 {
            (SIN144, COS144)
        } else {
            (SIN72, COS72)
        };
        let turned_x = *x * cos + *z * sin;
        let turned_z = *z * cos - *x * sin;
        *x = turned_x;
        *z = turned_z.abs();
    }
}

/// The subdivision depth that brings a point at `dist` (in units of the
/// central patch) inside it when each level grows by `growth`.
fn depth_for(dist: f64, growth: f64) -> i32 {
    // Non-finite points end up at depth 0; finite ones never need 1000.
    ((dist.ln() / growth.ln()).ceil() as i32).clamp(0, 1000)
}

fn max3(a: f64, b: f64, c: f64) -> f64 {
    a.max(b).max(c)
}

/// Half tiles of the kite-and-dart (P2) and rhomb (P3) tilings.
#[derive(Clone, Copy)]
enum HalfTile {
    Kite,
    Dart,
}

/// Tilings 26 (`rhombs` false: kites and darts, five darts forming a star
/// at the centre) and 27 (`rhombs` true: wide and narrow rhombs).
pub(super) fn kites_and_darts(x: f64, z: f64, rhombs: bool) -> f64 {
    let (mut x, mut z) = (x, z);
    let r = (x * x + z * z).sqrt();
    if r <= EPSILON {
        return 1.0;
    }
    fold_to_wedge(&mut x, &mut z, r);
    if rhombs {
        x *= INVPHI;
        z *= INVPHI;
    }
    let dist = (SIN108 * x - COS108 * z).abs() / COS18;
    let depth = depth_for(dist, SQRPHI);
    let shrink = INVSQRPHI.powf(depth as f64);
    x *= shrink;
    z *= shrink;
    if depth % 2 == 1 {
        let turned_x = x * COS36 + z * SIN36;
        let turned_z = z * COS36 - x * SIN36;
        x = turned_x;
        z = turned_z.abs();
    }
    let mut tile = HalfTile::Kite;
    for _ in 0..depth * 2 {
        z = z.abs();
        (tile, x, z) = match tile {
            HalfTile::Kite if z < (x - INVPHI) * TAN144 => (HalfTile::Dart, x * PHI, z * PHI),
            HalfTile::Kite => {
                let (dx, dz) = (x - COS36, z - SIN36);
                let turned_x = dx * COS108 - dz * SIN108;
                let turned_z = dz * COS108 + dx * SIN108;
                (HalfTile::Kite, turned_x * PHI, turned_z * PHI)
            }
            HalfTile::Dart if z < (x - INVPHI) * TAN108 => {
                let turned_x = x * COS36 + z * SIN36;
                let turned_z = z * COS36 - x * SIN36;
                (HalfTile::Kite, turned_x * PHI, turned_z * PHI)
            }
            HalfTile::Dart => {
                let dx = x - 1.0;
                let turned_x = dx * COS144 + z * SIN144;
                let turned_z = z * COS144 - dx * SIN144;
                (HalfTile::Dart, turned_x * PHI, turned_z * PHI)
            }
        };
    }
    let z = z.abs();
    // The two kinds: below one half and above it.
    let low = |d1: f64, d2: f64| max3(0.5 - d1 / 2.0, 0.5 - d2 / 2.0, 0.0).min(0.5 - GAP);
    let high = |d1: f64, d2: f64| max3(1.0 - d1 / 2.0, 1.0 - d2 / 2.0, 0.5 + GAP);
    match (tile, rhombs) {
        (HalfTile::Kite, true) if z < (x - INVPHI) * TAN72 => high(
            (SIN72 * (x - INVPHI) - COS72 * z).abs() * RHOMB_SCALE,
            (SIN108 * (x - 1.0) - COS108 * z).abs() * RHOMB_SCALE,
        ),
        (HalfTile::Kite, true) => low(
            z.abs() * RHOMB_SCALE,
            (SIN72 * (x - INVPHI) - COS72 * z).abs() * RHOMB_SCALE,
        ),
        (HalfTile::Kite, false) => low(
            (SIN36 * x - COS36 * z).abs() * KITE_SCALE,
            (SIN108 * (x - 1.0) - COS108 * z).abs() * KITE_SCALE,
        ),
        (HalfTile::Dart, true) => low(
            (SIN36 * x - COS36 * z).abs() * RHOMB_SCALE,
            (SIN144 * (x - 1.0) - COS144 * z).abs() * RHOMB_SCALE,
        ),
        (HalfTile::Dart, false) => high(
            z.abs() * KITE_SCALE,
            (SIN144 * (x - 1.0) - COS144 * z).abs() * KITE_SCALE,
        ),
    }
}

/// Tiles of the pentagon (P1) tiling; the flags say which half of the
/// parent the piece came from.
#[derive(Clone, Copy)]
enum P1Tile {
    Pentagon1,
    Pentagon2 { inside_quad: bool },
    Pentagon3 { inside_wedge: bool },
    Star,
    Boat { inside_wedge: bool },
    Diamond { side_a: bool },
}

/// The distance from a pentagon's edge, for points folded into its wedge.
fn pentagon_edge(x: f64) -> f64 {
    (x - 0.5 / TAN36).abs() * RHOMB_SCALE * INVPHI
}

/// The distance from a star point's edge.
fn star_edge(x: f64, z: f64) -> f64 {
    (SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z).abs() * RHOMB_SCALE * INVPHI
}

/// Folds a point around a pentagon's centre into one tenth of it.
fn fold_pentagon(x: &mut f64, z: &mut f64) {
    let r = (*x * *x + *z * *z).sqrt();
    fold_to_wedge(x, z, r);
}

/// One subdivision step of a P1 tile: the child tile and the point in its
/// frame.
fn p1_step(tile: P1Tile, x: f64, z: f64) -> (P1Tile, f64, f64) {
    use P1Tile::*;
    match tile {
        Pentagon1 => {
            let (mut x, mut z) = (x, z);
            fold_pentagon(&mut x, &mut z);
            if z < (x - 0.5 / TAN36) * TAN54 + 0.5 {
                let x = x - 0.5 / TAN36 - INVPHI * 0.5 * COS72 / SIN36;
                (Pentagon2 { inside_quad: false }, x * PHI, z * PHI)
            } else {
                let turned_x = x * COS36 + z * SIN36;
                let turned_z = z * COS36 - x * SIN36;
                (Star, turned_x * PHI, turned_z * PHI)
            }
        }
        Pentagon2 { inside_quad: true } => {
            let corner = INVSQRPHI * 0.5 / SIN36;
            if z < (x - corner) * TAN54 {
                (Pentagon1, (x - 0.5 / SIN36) * PHI, z * PHI)
            } else if z < (x - corner) * TAN162 {
                (Diamond { side_a: true }, -x * PHI, z * PHI)
            } else {
                let turned_x = x * COS108 - z * SIN108 + INVPHI * 0.5 / SIN36;
                let turned_z = z * COS108 + x * SIN108;
                (Pentagon2 { inside_quad: true }, turned_x * PHI, turned_z * PHI)
            }
        }
        Pentagon2 { inside_quad: false } => {
            if z < (x + 0.5 / SIN36) * TAN18 {
                let x = x + 0.5 / SIN36 - INVSQRPHI * 0.5 / SIN36;
                (Diamond { side_a: false }, x * PHI, z * PHI)
            } else {
                let turned_x = -(x * COS36 + z * SIN36) - COS72 * 0.5 / SIN36;
                let turned_z = (z * COS36 - x * SIN36) - SIN72 * 0.5 / SIN36;
                (Pentagon3 { inside_wedge: false }, turned_x * PHI, turned_z * PHI)
            }
        }
        Pentagon3 { inside_wedge } => {
            let notch = INVSQRPHI * 0.5 * COS72 / SIN36;
            if inside_wedge && x > notch {
                let x = -(x - notch - INVPHI * 0.5 / TAN36);
                (Pentagon2 { inside_quad: true }, x * PHI, z * PHI)
            } else if !inside_wedge && x < 0.5 * COS108 / SIN36 {
                let turned_x = x * COS144 + z * SIN144 - 0.5 / SIN36;
                let turned_z = z * COS144 - x * SIN144;
                (Pentagon2 { inside_quad: false }, turned_x * PHI, turned_z * PHI)
            } else if !inside_wedge && z > (x - INVSQRPHI * 0.5 / SIN36) * TAN126 {
                let turned_x = -(x * COS36 - z * SIN36) - COS72 * 0.5 / SIN36;
                let turned_z = (z * COS36 + x * SIN36) - SIN72 * 0.5 / SIN36;
                (Pentagon3 { inside_wedge: false }, turned_x * PHI, turned_z * PHI)
            } else {
                (Boat { inside_wedge }, x * PHI, z * PHI)
            }
        }
        Star => {
            if x < INVPHI * 0.5 / TAN36 {
                (Pentagon1, x * PHI, z * PHI)
            } else {
                let x = -(x - INVPHI / TAN36);
                (Pentagon3 { inside_wedge: true }, x * PHI, z * PHI)
            }
        }
        Boat { inside_wedge } => {
            if inside_wedge && x > PHI * 0.5 * COS108 / SIN36 {
                (Pentagon1, -x * PHI, z * PHI)
            } else {
                let (turned_x, turned_z) = if inside_wedge {
                    (x, z)
                } else {
                    (x * COS72 - z * SIN72, z * COS72 + x * SIN72)
                };
                let turned_x = turned_x + 0.5 / SIN36;
                (Pentagon3 { inside_wedge: true }, turned_x * PHI, turned_z * PHI)
            }
        }
        Diamond { side_a: true } => (Pentagon1, x * PHI, z * PHI),
        Diamond { side_a: false } => (Pentagon3 { inside_wedge: true }, x * PHI, z * PHI),
    }
}

/// The value of the P1 tile reached: six kinds (three pentagon
/// orientations, star, boat, diamond), sixths of the range.
fn p1_value(tile: P1Tile, x: f64, z: f64) -> f64 {
    use P1Tile::*;
    let kind = |k: f64, d: f64| {
        let lower = if k == 0.0 { 0.0 } else { k / 6.0 + GAP };
        ((k + 1.0) / 6.0 - d / 6.0).max(lower).min((k + 1.0) / 6.0 - GAP)
    };
    let (mut x, mut z) = (x, z);
    match tile {
        Pentagon1 => {
            fold_pentagon(&mut x, &mut z);
            kind(0.0, pentagon_edge(x))
        }
        Pentagon2 { .. } => {
            fold_pentagon(&mut x, &mut z);
            kind(1.0, pentagon_edge(x))
        }
        Pentagon3 { .. } => {
            fold_pentagon(&mut x, &mut z);
            kind(2.0, pentagon_edge(x))
        }
        Star => kind(3.0, star_edge(x, z)),
        Boat { .. } => {
            let d1 = (x - INVPHI * 0.5 * COS72 / SIN36).abs() * RHOMB_SCALE * INVPHI;
            let mut mx = -x;
            fold_pentagon(&mut mx, &mut z);
            let d2 = star_edge(mx, z);
            max3(5.0 / 6.0 - d1 / 6.0, 5.0 / 6.0 - d2 / 6.0, 4.0 / 6.0 + GAP).min(5.0 / 6.0 - GAP)
        }
        Diamond { .. } => {
            let d = (SIN18 * (x + INVPHI * 0.5 / SIN36) - COS18 * z).abs() * RHOMB_SCALE * INVPHI;
            kind(5.0, d)
        }
    }
}

/// Tiling 25: the pentagon (P1) Penrose tiling with a pentagon at the
/// centre.
pub(super) fn pentagons(x: f64, z: f64) -> f64 {
    let (mut x, mut z) = (x, z);
    let r = (x * x + z * z).sqrt();
    if r <= EPSILON {
        return 1.0;
    }
    fold_to_wedge(&mut x, &mut z, r);
    let depth = depth_for(x * 2.0 * TAN36, SQRPHI * SQRPHI);
    let shrink = (INVSQRPHI * INVSQRPHI).powf(depth as f64);
    x *= shrink;
    z *= shrink;
    let mut tile = P1Tile::Pentagon1;
    for _ in 0..depth * 4 {
        (tile, x, z) = p1_step(tile, x, z.abs());
    }
    p1_value(tile, x, z.abs())
}
