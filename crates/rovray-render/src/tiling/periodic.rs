//! Tilings 1 to 24: periodic tilings. Each reduces the point into one
//! period, folds it by the tiling's mirror symmetries into a small cell, and
//! measures how far it is from the centre of the tile it lies in.

use super::{across, along, wrap, SQRT2, SQRT2_2, SQRT3, SQRT3_2};

/// Tiling 1: unit squares.
pub(super) fn square(x: f64, z: f64) -> f64 {
    let band = |v: f64| {
        let a = v.abs();
        across(a - a.floor())
    };
    band(x).max(band(z))
}

/// Tiling 2: regular hexagons of unit side.
pub(super) fn hexagon(x: f64, z: f64) -> f64 {
    let mut x = wrap(x + 0.5, 3.0);
    let mut z = wrap(z, SQRT3);
    if z > SQRT3_2 {
        z = SQRT3 - z;
    }
    if x > 1.5 {
        x -= 1.5;
        z = SQRT3_2 - z;
    }
    if SQRT3 * x + z < SQRT3_2 {
        x = 0.5 - x;
        z = SQRT3_2 - z;
    }
    if x > 1.0 {
        x = 2.0 - x;
    }
    let d1 = 1.0 - z / SQRT3_2;
    let d2 = 1.0 - (SQRT3 * x + z - SQRT3_2) / SQRT3;
    d1.max(d2).clamp(0.0, 1.0)
}

/// The closeness to the edge of a unit equilateral triangle standing on
/// `z = 0` with its left corner at the origin, for points folded onto its
/// left half.
fn triangle_edge(x: f64, z: f64) -> f64 {
    let d1 = 1.0 - z * 2.0 * SQRT3;
    let d2 = 1.0 - (SQRT3 * x - z) * SQRT3;
    d1.max(d2)
}

/// Folds a point of the half cell `[0, 0.5] × [0, √3/2]` of a triangle row
/// into the upright triangle, toggling `kind` when it came from the
/// inverted one. `axis_toggles` says whether a point on the cell's left
/// edge counts as inverted.
fn fold_into_upright(x: &mut f64, z: &mut f64, kind: &mut i32, axis_toggles: bool) {
    if *x != 0.0 {
        if *z / *x > SQRT3 {
            *z = SQRT3_2 - *z;
            *x = 0.5 - *x;
            *kind = 1 - *kind;
        }
    } else {
        *z = SQRT3_2 - *z;
        *x = 0.5;
        if axis_toggles {
            *kind = 1 - *kind;
        }
    }
}

/// The two-kind value of a triangle row cell `[0, 1) × [0, √3)`, as
/// `(kind, closeness to the edge)`.
fn triangle_cell(mut x: f64, mut z: f64, mut kind: i32, axis_toggles: bool) -> (i32, f64) {
    if z > SQRT3_2 {
        z = SQRT3 - z;
        kind = 1 - kind;
    }
    if x > 0.5 {
        x = 1.0 - x;
    }
    fold_into_upright(&mut x, &mut z, &mut kind, axis_toggles);
    (kind, triangle_edge(x, z))
}

/// Tiling 3: equilateral triangles, upright and inverted.
pub(super) fn triangle(x: f64, z: f64) -> f64 {
    let x = x - x.floor();
    let z = wrap(z, SQRT3);
    let (kind, edge) = triangle_cell(x, z, 0, false);
    kind as f64 / 2.0 + 0.5 * edge
}

/// The lozenge value of a point folded into the half-row
/// `[0, 1] × [0, √3/2]`.
fn lozenge_cell(mut x: f64, mut z: f64) -> f64 {
    if 2.0 * z > SQRT3_2 {
        z = SQRT3_2 - z;
        x = 1.5 - x;
    }
    if x > 0.75 {
        x -= 1.0;
    }
    if x != 0.0 && z / x > SQRT3 {
        z = SQRT3_2 - z;
        x = 0.5 - x;
    }
    let d1 = 1.0 - z * 4.0 * SQRT3 / 3.0;
    let d2 = 1.0 - (SQRT3 * x - z).abs() * SQRT3 * 2.0 / 3.0;
    d1.max(d2)
}

/// Tiling 4: 60° lozenges all pointing the same way.
pub(super) fn lozenge(x: f64, z: f64) -> f64 {
    let mut x = x - x.floor();
    let mut z = wrap(z, SQRT3);
    if z > SQRT3_2 {
        z -= SQRT3_2;
        x += 0.5;
    }
    lozenge_cell(x, z)
}

/// Tiling 5: lozenges in three orientations (the "tumbling blocks").
pub(super) fn rhombus(x: f64, z: f64) -> f64 {
    let mut x = wrap(x + 0.5, 3.0);
    let mut z = wrap(z, SQRT3);
    let mut kind = 0;
    if z > SQRT3_2 {
        z = SQRT3 - z;
        kind = 2 - kind;
    }
    if x > 1.5 {
        x -= 1.5;
        z = SQRT3_2 - z;
        kind = 2 - kind;
    }
    if x < 0.5 {
        x = 1.0 - x;
        kind = 2 - kind;
    }
    x -= 0.5;
    let steep = x == 0.0 || z / x > SQRT3;
    if steep {
        // Turn the upright lozenge onto the flat one beside it.
        let turned_x = x / 2.0 + z * SQRT3_2;
        let turned_z = z / 2.0 - x * SQRT3_2;
        x = turned_x;
        z = turned_z;
        kind = 1;
    }
    (lozenge_cell(x, z) / 3.0 + kind as f64 / 3.0).clamp(0.0, 1.0)
}

/// One 2×1 rectangle cell: where its unit square lies relative to the
/// rectangle's middle, and whether the rectangle runs along z.
#[derive(Clone, Copy)]
struct Bar {
    dx: f64,
    dz: f64,
    along_z: bool,
}

const fn bar(dx: f64, dz: f64, along_z: bool) -> Bar {
    Bar { dx, dz, along_z }
}

/// The bar holding each unit square of a 4×4 period of tiling 6 (index
/// `x + 4z`).
const RECTANGLE_BARS: [Bar; 16] = [
    bar(0.0, 1.0, true),
    bar(2.0, 0.0, false),
    bar(2.0, 0.0, false),
    bar(3.0, 0.0, true),
    bar(0.0, 1.0, true),
    bar(1.0, 2.0, true),
    bar(3.0, 1.0, false),
    bar(3.0, 1.0, false),
    bar(0.0, 2.0, false),
    bar(1.0, 2.0, true),
    bar(2.0, 3.0, true),
    bar(4.0, 2.0, false),
    bar(1.0, 3.0, false),
    bar(1.0, 3.0, false),
    bar(2.0, 3.0, true),
    bar(3.0, 4.0, true),
];

/// The bar holding each unit square of a 4×4 period of tiling 18.
const RECTANGLE_PAIR_BARS: [Bar; 16] = [
    bar(0.0, 1.0, true),
    bar(1.0, 1.0, true),
    bar(3.0, 0.0, false),
    bar(3.0, 0.0, false),
    bar(0.0, 1.0, true),
    bar(1.0, 1.0, true),
    bar(3.0, 1.0, false),
    bar(3.0, 1.0, false),
    bar(1.0, 2.0, false),
    bar(1.0, 2.0, false),
    bar(2.0, 3.0, true),
    bar(3.0, 3.0, true),
    bar(1.0, 3.0, false),
    bar(1.0, 3.0, false),
    bar(2.0, 3.0, true),
    bar(3.0, 3.0, true),
];

/// The point's bar in a 4×4 period of 2×1 rectangles, as
/// `(runs along z, closeness to the bar's edge)`.
fn bar_cell(x: f64, z: f64, bars: &[Bar; 16]) -> (bool, f64) {
    let mut x = wrap(x, 4.0);
    let mut z = wrap(z, 4.0);
    let index = x as i32 + z as i32 * 4;
    let b = usize::try_from(index)
        .ok()
        .and_then(|i| bars.get(i))
        .copied()
        .unwrap_or(bar(0.0, 0.0, true));
    x -= b.dx;
    z -= b.dz;
    if b.along_z {
        (true, across(x).max(along(z)))
    } else {
        (false, along(x).max(across(z)))
    }
}

/// Tiling 6: 2×1 rectangles in a pinwheel.
pub(super) fn rectangle(x: f64, z: f64) -> f64 {
    let (along_z, edge) = bar_cell(x, z, &RECTANGLE_BARS);
    let kind = if along_z { 1.0 } else { 0.0 };
    (edge / 2.0 + kind / 2.0).abs()
}

/// Tiling 18: pairs of 2×1 rectangles forming squares, alternating in
/// direction.
pub(super) fn rectangle_pair(x: f64, z: f64) -> f64 {
    let (along_z, edge) = bar_cell(x, z, &RECTANGLE_PAIR_BARS);
    let kind = if along_z { 1.0 } else { 0.0 };
    ((edge + kind) / 2.0).abs()
}

/// Tiling 7: octagons and squares.
pub(super) fn octagon_square(x: f64, z: f64) -> f64 {
    let period = SQRT2 + 1.0;
    let fold = |v: f64| (wrap(v, period) - (SQRT2_2 + 0.5)).abs();
    let (mut x, mut z) = (fold(x), fold(z));
    if z > x {
        std::mem::swap(&mut x, &mut z);
    }
    if x + z < SQRT2_2 {
        return (x + z) / SQRT2;
    }
    let d1 = 1.0 - z;
    let d2 = (SQRT2 + SQRT2_2 - (x + z)) / SQRT2;
    // POV-Ray keeps the octagons just above one half.
    0.500000000001f64.max(d1.max(d2))
}

/// Tiling 8: rows of squares between rows of triangles.
pub(super) fn square_triangle(x: f64, z: f64) -> f64 {
    let mut x = x - x.floor();
    let mut z = z - (2.0 + SQRT3) * (z / (SQRT3 + 2.0)).floor();
    if z > SQRT3_2 + 1.0 {
        z -= SQRT3_2 + 1.0;
        x += if x > 0.5 { -0.5 } else { 0.5 };
    }
    if x > 0.5 {
        x = 1.0 - x;
    }
    z -= 1.0;
    if z > 0.0 {
        let mut kind = 0;
        fold_into_upright(&mut x, &mut z, &mut kind, true);
        let d1 = 1.0 - 2.0 * z * SQRT3;
        let d2 = 1.0 - (SQRT3 * x - z) * SQRT3;
        return (kind as f64 + d1.max(d2)) / 3.0;
    }
    if z < -0.5 {
        z = -1.0 - z;
    }
    if x > 0.5 {
        x = 1.0 - x;
    }
    let d1 = (2.0 + 2.0 * SQRT3 * x.abs()).min(3.0);
    let d2 = (2.0 + 2.0 * SQRT3 * z.abs()).min(3.0);
    (5.0000001 - d1.min(d2)) / 3.0
}

/// The hexagon part of tilings 9, 19 and 20, with POV-Ray's lower bound
/// for the hexagon's range (it differs between them).
fn hexagon_among_triangles(x: f64, z: f64, floor: f64) -> f64 {
    let d1 = 2.0 + 2.0 * (z * SQRT3);
    let d2 = 2.0 + 2.0 * (SQRT3 * x + z - SQRT3_2) * SQRT3_2;
    (5.0 - d1.min(d2)).max(floor) / 3.0
}

/// Tiling 9: hexagons with triangles between them (trihexagonal).
pub(super) fn hexagon_triangle(x: f64, z: f64) -> f64 {
    let mut x = wrap(x + 0.5, 2.0);
    let mut z = z - 2.0 * SQRT3 * (z / (SQRT3 * 2.0)).floor();
    let mut kind = 0;
    if z > SQRT3 {
        z -= SQRT3;
        x += if x < 1.0 { 1.0 } else { -1.0 };
    }
    if z > SQRT3_2 {
        z = SQRT3 - z;
        kind = 1 - kind;
    }
    if x > 1.0 {
        x = 2.0 - x;
    }
    if SQRT3 * x + z < SQRT3_2 {
        let d1 = 1.0 - z * 2.0 * SQRT3;
        let d2 = 1.0 + ((SQRT3 * x + z) - SQRT3_2) * SQRT3;
        (kind as f64 + d1.max(d2)) / 3.0
    } else {
        hexagon_among_triangles(x, z, 2.0000001)
    }
}

/// Tiling 10: unit squares, every other row shifted by half a square.
pub(super) fn square_offset(x: f64, z: f64) -> f64 {
    let mut z = wrap(z, 2.0);
    let mut x = x;
    if z > 1.0 {
        x += 0.5;
        z -= 1.0;
    }
    x -= x.floor();
    across(x).max(across(z))
}

/// One cell of the 3×3 period of tilings 11 and 12: a unit square at the
/// centre and four 2×1 rectangles turning around it. Kind 0 is the square,
/// 1 the rectangles along x, 2 those along z.
fn square_rectangle_cell(mut x: f64, mut z: f64) -> f64 {
    let index = x as i32 + z as i32 * 3;
    let kind = match index {
        0 | 3 => {
            z -= 1.0;
            2
        }
        1 | 2 => {
            x -= 2.0;
            1
        }
        4 => {
            x -= 1.0;
            z -= 1.0;
            0
        }
        5 | 8 => {
            x -= 2.0;
            z -= 2.0;
            2
        }
        6 | 7 => {
            x -= 1.0;
            z -= 2.0;
            1
        }
        _ => 2,
    };
    let (ex, ez) = match kind {
        1 => (along(x), across(z)),
        2 => (across(x), along(z)),
        _ => (across(x), across(z)),
    };
    (ex.max(ez) + kind as f64) / 3.0
}

/// Tiling 11: squares each ringed by four 2×1 rectangles, all turning the
/// same way.
pub(super) fn square_rectangle(x: f64, z: f64) -> f64 {
    square_rectangle_cell(wrap(x, 3.0), wrap(z, 3.0))
}

/// Tiling 12: like tiling 11, mirrored in alternate periods.
pub(super) fn rectangle_square(x: f64, z: f64) -> f64 {
    let fold = |v: f64| (wrap(v, 6.0) - 3.0).abs();
    square_rectangle_cell(fold(x), fold(z))
}

/// Tilings 13 and 14: squares cut by their diagonals into a square and
/// four surrounding pieces, with three kinds (13) or, when `five` is set,
/// the four pieces each their own kind (14).
pub(super) fn square_internal(x: f64, z: f64, five: bool) -> f64 {
    let unfold = |v: f64| wrap(v * SQRT2, 4.0) - 2.0;
    let (x, z) = (unfold(x), unfold(z));
    let left = if x < 0.0 { 1.0 } else { 0.0 };
    let near = if z < 0.0 { 2.0 } else { 3.0 };
    let (x, z) = (x.abs(), z.abs());
    let index = x as i32 + z as i32 * 2;
    let diagonal = |a: f64, b: f64| SQRT2 * (a - b).abs();
    if !five {
        return match index {
            0 => {
                let c = |v: f64| (v - 0.5).max(0.0) * 2.0;
                c(x).max(c(z)) / 3.0
            }
            1 => {
                let a = (2.0 + (1.5 - x).abs() * 2.0) / 3.0;
                if z > 0.5 {
                    a.max((3.0 - diagonal(x, z)) / 3.0)
                } else {
                    a
                }
            }
            2 => {
                let a = (1.0 + (1.5 - z).abs() * 2.0) / 3.0;
                if x > 0.5 {
                    a.max((2.0 - diagonal(x, z)) / 3.0)
                } else {
                    a
                }
            }
            3 if x > z => ((2.0 + (1.5 - x).abs() * 2.0) / 3.0).max((3.0 - diagonal(z, x)) / 3.0),
            3 => ((1.0 + (1.5 - z).abs() * 2.0) / 3.0).max((2.0 - diagonal(x, z)) / 3.0),
            _ => 0.0,
        };
    }
    match index {
        0 => {
            let c = |v: f64| (v - 0.5).max(0.0) * 2.0;
            (4.000001 + c(x).max(c(z))) / 5.0
        }
        1 => {
            let a = (1.5 - x).abs() * 2.0;
            let a = if z > 0.5 { a.max(1.0 - diagonal(x, z)) } else { a };
            (a + left) / 5.0
        }
        2 => {
            let a = (1.5 - z).abs() * 2.0;
            let a = if x > 0.5 { a.max(1.0 - diagonal(x, z)) } else { a };
            (a + near) / 5.0
        }
        3 if x > z => (((1.5 - x).abs() * 2.0).max(1.0 - diagonal(z, x)) + left) / 5.0,
        3 => (((1.5 - z).abs() * 2.0).max(1.0 - diagonal(x, z)) + near) / 5.0,
        _ => 0.0,
    }
}

/// Tiling 15: 2×2 squares with unit squares between them.
pub(super) fn square_double(x: f64, z: f64) -> f64 {
    let mut x = wrap(x, 5.0);
    let mut z = wrap(z, 5.0);
    let index = x as i32 + z as i32 * 5;
    // The big squares' range starts just above one half.
    const BIG: f64 = 0.50000001;
    let (dx, dz, kind) = match index {
        0 => (0.0, 0.0, 0.0),
        1 | 2 => (2.0, 0.0, BIG),
        3 | 4 | 8 | 9 => (4.0, 1.0, BIG),
        5 | 6 | 10 | 11 => (1.0, 2.0, BIG),
        7 => (2.0, 1.0, 0.0),
        12 | 13 | 17 | 18 => (3.0, 3.0, BIG),
        14 => (4.0, 2.0, 0.0),
        15 | 20 => (0.0, 4.0, BIG),
        16 => (1.0, 3.0, 0.0),
        21 | 22 => (2.0, 5.0, BIG),
        23 => (3.0, 4.0, 0.0),
        19 | 24 => (5.0, 4.0, BIG),
        _ => (0.0, 0.0, BIG),
    };
    x -= dx;
    z -= dz;
    let edge = if kind != 0.0 {
        along(x).max(along(z))
    } else {
        across(x).max(across(z))
    };
    (edge / 2.0 + kind).abs()
}

/// Tilings 16 and 17: hexagons, squares and triangles (rhombitrihexagonal),
/// with three kinds (16) or six (17: each square and triangle orientation
/// its own kind).
pub(super) fn hexagon_square_triangle(x: f64, z: f64, six: bool) -> f64 {
    let mut x = x + 0.5;
    x -= (3.0 + SQRT3) * (x / (3.0 + SQRT3)).floor();
    let mut z = z - 2.0 * (1.0 + SQRT3) * (z / ((SQRT3 + 1.0) * 2.0)).floor();
    let (mut mirror_x, mut mirror_z, mut turned) = (0, 0, 0);
    if x > SQRT3_2 + 1.5 {
        x -= SQRT3_2 + 1.5;
        z += if z < SQRT3 + 1.0 {
            SQRT3_2 + 0.5
        } else {
            -(SQRT3_2 + 0.5)
        };
    }
    if z > SQRT3 + 1.0 {
        z -= SQRT3 + 1.0;
    }
    if z > 0.5 + SQRT3_2 {
        z = SQRT3 + 1.0 - z;
        mirror_z = 1 - mirror_z;
    }
    if x > 1.0 + SQRT3_2 {
        x = SQRT3 + 2.0 - x;
        mirror_x = 1 - mirror_x;
    }
    if SQRT3 * x + z < SQRT3_2 + 2.0 && x < 0.5 + SQRT3_2 {
        // Turn the lower left part by 60° onto the part beside the hexagon.
        z -= 0.5 + SQRT3_2;
        x -= 1.0 + SQRT3_2;
        let turned_x = x / 2.0 - z * SQRT3_2;
        let turned_z = z / 2.0 + x * SQRT3_2;
        z = turned_z + (0.5 + SQRT3_2);
        x = turned_x + (1.0 + SQRT3_2);
        turned = 1 - turned;
        if z < 0.0 {
            z = -z;
        }
        if x > 1.0 + SQRT3_2 {
            x = SQRT3 + 2.0 - x;
            mirror_x = 1 - mirror_x;
            mirror_z = 1 - mirror_z;
        }
    }
    if SQRT3 * x + z >= SQRT3_2 + 2.0 && z >= 0.5 {
        let z = (z - 0.5).abs();
        let x = (x - SQRT3_2).abs();
        let d1 = 2.0 * z * SQRT3;
        let d2 = (SQRT3 * x + z) * SQRT3 - 1.5;
        return if six {
            (6.0 - d1.min(d2)).max(5.000001) / 6.0
        } else {
            (3.0 - d1.min(d2)).max(2.0000001) / 3.0
        };
    }
    if z >= 0.5 {
        return 0.0;
    }
    if x > SQRT3_2 + 0.5 {
        let x = x - (SQRT3_2 + 0.5);
        let z = z - 0.5;
        let d1 = (1.0 + z * 2.0 * SQRT3).max(0.0);
        let d2 = (1.0 - x * 2.0 * SQRT3).max(0.0);
        if six {
            let kind = turned as f64 * (1.000001 + ((mirror_x + mirror_z) % 2) as f64);
            (d1.max(d2) + kind) / 6.0
        } else {
            d1.max(d2) / 3.0
        }
    } else {
        let x = (x - (SQRT3_2 + 0.5)).abs();
        let d2 = (SQRT3 * z + x) * SQRT3 + 0.5;
        let d1 = 2.0 - x * 2.0 * SQRT3;
        if six {
            let base = if (turned + mirror_x) % 2 == 1 { 2.0 } else { 3.0 };
            (base + d1.max(d2)) / 6.0
        } else {
            d1.max(d2) / 3.0
        }
    }
}

/// One step folding a twisted row of tilings 19 and 20 onto the next: a
/// point beyond `x_from`, above (or below) `z_edge`, moves back by `x_from`
/// and up by `dz`.
struct TwistShift {
    x_from: f64,
    above: bool,
    z_edge: f64,
    dz: f64,
}

const TWIST_RIGHT: [TwistShift; 3] = [
    TwistShift {
        x_from: 4.5,
        above: true,
        z_edge: SQRT3,
        dz: -SQRT3_2,
    },
    TwistShift {
        x_from: 5.0,
        above: false,
        z_edge: SQRT3_2,
        dz: SQRT3,
    },
    TwistShift {
        x_from: 2.5,
        above: false,
        z_edge: SQRT3,
        dz: SQRT3_2,
    },
];

const TWIST_LEFT: [TwistShift; 3] = [
    TwistShift {
        x_from: 2.0,
        above: false,
        z_edge: SQRT3_2,
        dz: SQRT3,
    },
    TwistShift {
        x_from: 4.5,
        above: false,
        z_edge: SQRT3,
        dz: SQRT3_2,
    },
    TwistShift {
        x_from: 2.5,
        above: true,
        z_edge: SQRT3,
        dz: -SQRT3_2,
    },
];

/// Tilings 19 and 20: hexagons each surrounded by triangles, the rows
/// shifted so the pattern twists to the right (19) or left (20)
/// (snub hexagonal).
pub(super) fn hexagon_triangle_twisted(x: f64, z: f64, right: bool) -> f64 {
    let mut x = x;
    let mut row = (z / SQRT3_2) as i32 / 3;
    if z < 0.0 {
        row -= 1;
    }
    if right {
        x += row as f64 / 2.0;
    } else {
        x -= row as f64 / 2.0;
    }
    let mut z = z - 3.0 * SQRT3_2 * (z / (3.0 * SQRT3_2)).floor();
    x = wrap(x + 7.0, 7.0);
    for s in if right { &TWIST_RIGHT } else { &TWIST_LEFT } {
        let beyond = if s.above { z > s.z_edge } else { z < s.z_edge };
        if x > s.x_from && beyond {
            x -= s.x_from;
            z += s.dz;
        }
    }
    let mut kind = 0;
    let mut band = (z / SQRT3_2) as i32;
    if band == 2 {
        band = 1;
        z = 2.0 * SQRT3 - z;
        kind = 1 - kind;
    }
    if band == 0 || x > 2.0 || z + SQRT3 * x < SQRT3 || SQRT3 * x - z > SQRT3 {
        let x = x - x.floor();
        let z = wrap(z, SQRT3);
        let (kind, edge) = triangle_cell(x, z, kind, true);
        return (kind as f64 + edge) / 3.0;
    }
    let z = z - SQRT3_2;
    let x = if x > 1.0 { 2.0 - x } else { x };
    hexagon_among_triangles(x, z, 2.000001)
}

/// Tiling 21: squares and triangles, the squares turned (snub square).
pub(super) fn square_triangle_rotated(x: f64, z: f64) -> f64 {
    let period = 1.0 + SQRT3;
    let half = 0.5 + SQRT3_2;
    let mut x = wrap(x, period);
    let mut z = wrap(z, period);
    let (mut flipped, mut right_half) = (0, false);
    if z > half {
        z = 1.0 + SQRT3 - z;
        flipped = 1 - flipped;
    }
    if x > half {
        x = 1.0 + SQRT3 - x;
        flipped = 1 - flipped;
        right_half = true;
    }
    let beyond_x = 2.0 * x + (SQRT3 - 1.0) * 2.0 * z / (SQRT3 + 1.0) > SQRT3;
    let beyond_z = 2.0 * z * SQRT3 + (SQRT3 - 3.0) * 2.0 * x / (SQRT3 + 1.0) > SQRT3;
    let kind = match (beyond_x, beyond_z) {
        (false, false) => 2 * right_half as i32,
        (true, false) => {
            let old_x = x;
            x = z;
            z = SQRT3_2 + 0.5 - old_x;
            if right_half {
                1 + 2 * flipped
            } else {
                3 - 2 * flipped
            }
        }
        (false, true) => {
            let old_z = z;
            z = x;
            x = SQRT3_2 + 0.5 - old_z;
            if right_half {
                3 - 2 * flipped
            } else {
                1 + 2 * flipped
            }
        }
        (true, true) => {
            x = SQRT3_2 + 0.5 - x;
            z = SQRT3_2 + 0.5 - z;
            if right_half {
                0
            } else {
                2
            }
        }
    };
    if x == 0.0 {
        x = 0.0;
        z = 0.0;
    }
    let slope = (z * 2.0 * SQRT3) - SQRT3 + x * 2.0;
    if slope < 0.0 {
        let d1 = -1.5 / SQRT3 * slope;
        let d2 = 2.0 * x * SQRT3;
        return (kind as f64 + 1.0 - d1.min(d2)) / 6.0;
    }
    let s = (slope * (1.5 / SQRT3)).min(1.0);
    if flipped == 1 {
        ((6.0 - s) / 6.0).clamp(5.000001 / 6.0, 1.0)
    } else {
        ((5.0 - s) / 6.0).clamp(4.000001 / 6.0, 5.0 / 6.0)
    }
}

/// Tiling 22: dodecagons with triangles between them (truncated hexagonal).
pub(super) fn dodecagon_triangle(x: f64, z: f64) -> f64 {
    let mut x = x - (2.0 + SQRT3) * (x / (2.0 + SQRT3)).floor();
    let mut z = z - (3.0 + 2.0 * SQRT3) * (z / (3.0 + 2.0 * SQRT3)).floor();
    let mut toggle = 0;
    if z > SQRT3 + 1.5 {
        z -= SQRT3 + 1.5;
        x += (if x < 1.0 + SQRT3_2 { 1.0 } else { -1.0 }) * (1.0 + SQRT3_2);
    }
    if x > 1.0 + SQRT3_2 {
        x = 2.0 + SQRT3 - x;
    }
    if z > 1.0 + SQRT3_2 {
        z = 2.0 + SQRT3 - z;
        toggle = 1 - toggle;
    }
    let mut d2 = x - SQRT3_2 - 0.5 + z * SQRT3;
    if d2 < 0.0 {
        let (tx, tz) = (x, z);
        x = (1.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
        z = (3.0 + SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
        d2 = -d2;
    }
    let d1 = z * 3.0;
    let d3 = (z - SQRT3_2 - 0.5 + x * SQRT3) * SQRT3;
    let d2 = d2 * SQRT3;
    let d4 = x * 3.0;
    if d3 < 0.0 {
        (d3.max(-1.0) + (1 + toggle) as f64) / 3.0
    } else {
        let r = d1.min(d2).min(d3).min(d4).min(1.0);
        (3.0000001 - r) / 3.0
    }
}

/// Tilings 23 and 24: dodecagons, hexagons and squares (truncated
/// trihexagonal), with three kinds (23) or five (24: each square
/// orientation its own kind).
pub(super) fn dodecagon_hexagon(x: f64, z: f64, five: bool) -> f64 {
    let mut x = x - (3.0 + SQRT3) * (x / (3.0 + SQRT3)).floor();
    let mut z = z - (3.0 + 3.0 * SQRT3) * (z / (3.0 + 3.0 * SQRT3)).floor();
    let (mut mirror_x, mut mirror_z) = (0, 0);
    if z > 1.5 * SQRT3 + 1.5 {
        z -= 1.5 * SQRT3 + 1.5;
        x += (if x < 1.5 + SQRT3_2 { 1.0 } else { -1.0 }) * (1.5 + SQRT3_2);
    }
    if x > 1.5 + SQRT3_2 {
        x = 3.0 + SQRT3 - x;
        mirror_x = 1 - mirror_x;
    }
    if z > 1.0 + SQRT3 {
        z = 2.0 + 2.0 * SQRT3 - z;
        mirror_z = 1 - mirror_z;
    }
    if x - SQRT3_2 - 1.5 + z * SQRT3 < 0.0 {
        let (tx, tz) = (x, z);
        x = (3.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
        z = (3.0 + 3.0 * SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
    }
    let d2 = x - SQRT3_2 - 2.5 + z * SQRT3;
    let d1 = (z * 2.0) - SQRT3;
    let d3 = z - 1.5 * SQRT3 - 0.5 + x * SQRT3;
    let d4 = (x - 0.5) * 2.0;
    let kinds = if five { 5.0 } else { 3.0 };
    let r = if d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0 {
        let r = d1.min(d2).min(d3).min(d4).min(1.0);
        if five {
            5.000001 - r
        } else {
            3.000001 - r
        }
    } else {
        let d5 = 2.0 * z - 2.0 * SQRT3 - 1.0;
        if d5 >= 0.0 {
            2.0 - d5.min(-d4)
        } else {
            let d6 = SQRT3 * x - z - SQRT3_2 + 0.5;
            let d7 = d6 - 2.0;
            if d6 < 0.0 && d7 < 0.0 {
                1.0 - (-d6).min(-d3).min(-d5).min(1.0)
            } else if d6 >= 0.0 && d7 >= 0.0 {
                1.0 - d7.min(-d1).min(1.0)
            } else {
                let m = d6.min(-d2).min(-d7);
                if five {
                    ((mirror_z + mirror_x) % 2) as f64 + 3.0 - m
                } else {
                    2.0 - m
                }
            }
        }
    };
    r / kinds
}
