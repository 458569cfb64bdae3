//! The `tiling N` pattern: 27 tilings of the xz plane by regular and
//! semi-regular polygons, rectangles and Penrose tiles.
//!
//! Every tiling returns a value in 0..1 laid out the same way: with `n` tile
//! kinds, kind `k` covers `k/n` (its centre) up to `(k+1)/n` (its edge), so a
//! colour map can give each kind a colour and a bevelled joint. The values
//! follow POV-Ray 3.7 exactly, including its small offsets that keep one
//! kind's range from touching the next; each tiling is written here as a fold
//! of the plane into one fundamental cell followed by a distance to the cell's
//! tile edges.

mod penrose;
mod periodic;

/// √3.
const SQRT3: f64 = 1.7320508075688772;
/// √3 / 2, the height of a unit equilateral triangle.
const SQRT3_2: f64 = 0.8660254037844386;
/// √2.
const SQRT2: f64 = std::f64::consts::SQRT_2;
/// √2 / 2.
const SQRT2_2: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The value of tiling number `n` at the pattern-space point `(x, z)`.
/// Numbers outside 1..=27 give the square tiling, as in POV-Ray.
pub fn value(n: i32, x: f64, z: f64) -> f64 {
    use periodic::*;
    match n {
        2 => hexagon(x, z),
        3 => triangle(x, z),
        4 => lozenge(x, z),
        5 => rhombus(x, z),
        6 => rectangle(x, z),
        7 => octagon_square(x, z),
        8 => square_triangle(x, z),
        9 => hexagon_triangle(x, z),
        10 => square_offset(x, z),
        11 => square_rectangle(x, z),
        12 => rectangle_square(x, z),
        13 => square_internal(x, z, false),
        14 => square_internal(x, z, true),
        15 => square_double(x, z),
        16 => hexagon_square_triangle(x, z, false),
        17 => hexagon_square_triangle(x, z, true),
        18 => rectangle_pair(x, z),
        19 => hexagon_triangle_twisted(x, z, true),
        20 => hexagon_triangle_twisted(x, z, false),
        21 => square_triangle_rotated(x, z),
        22 => dodecagon_triangle(x, z),
        23 => dodecagon_hexagon(x, z, false),
        24 => dodecagon_hexagon(x, z, true),
        25 => penrose::pentagons(x, z),
        26 => penrose::kites_and_darts(x, z, false),
        27 => penrose::kites_and_darts(x, z, true),
        _ => square(x, z),
    }
}

/// `v` reduced into `[0, period)` by whole periods.
fn wrap(v: f64, period: f64) -> f64 {
    v - period * (v / period).floor()
}

/// 0 on the midline of a unit band, 1 at its two borders.
fn across(v: f64) -> f64 {
    2.0 * (v - 0.5).abs()
}

/// Along a 2-unit bar centred on 0: 0 on its middle unit, rising to 1 at
/// its ends.
fn along(v: f64) -> f64 {
    2.0 * (v.abs().max(0.5) - 0.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_stay_in_the_unit_range() {
        for n in 0..=28 {
            for i in -40..40 {
                for j in -40..40 {
                    let (x, z) = (i as f64 * 0.173 + 0.01, j as f64 * 0.219 - 0.02);
                    let v = value(n, x, z);
                    assert!((0.0..=1.0).contains(&v), "tiling {n} at ({x}, {z}) gave {v}");
                }
            }
        }
    }

    #[test]
    fn square_tiles_are_zero_at_centres_and_one_at_joints() {
        assert_eq!(value(1, 0.5, 0.5), 0.0);
        assert_eq!(value(1, 1.0, 0.3), 1.0);
        assert_eq!(value(1, -3.5, 7.5), 0.0);
    }

    #[test]
    fn two_kind_tilings_split_the_range_at_one_half() {
        // tiling 3: triangles pointing up and down alternate along x.
        let up = value(3, 0.5, 0.3);
        let down = value(3, 0.95, 0.5);
        assert!(up < 0.5 && down >= 0.5, "{up} {down}");
    }

    #[test]
    fn the_origin_of_penrose_tilings_is_a_joint() {
        for n in 25..=27 {
            assert_eq!(value(n, 0.0, 0.0), 1.0);
        }
    }
}
