//! Sampling images as POV-Ray 3.7 does: a pattern-space point becomes a
//! pixel position through the map type (planar, spherical, cylindrical,
//! torus), `repeat`, `offset` and `once`; pixels are read directly or
//! interpolated (bilinear, bicubic, normalised distance). Used by
//! `image_map` pigments, `image_pattern` and `bump_map` normals.

use glam::DVec3;
use rovray_scene::{ImageData, ImageMap, MapType, Rgbft, GREY_WEIGHTS};
use std::f64::consts::{PI, TAU};

/// POV-Ray's EPSILON, added so that pixel edges fall to the next pixel.
const EPS: f64 = 1e-10;

/// What `image_map` shows where a `once` image does not reach.
const CLEAR: Rgbft = Rgbft::new(1.0, 1.0, 1.0, 0.0, 1.0);

/// The angle of (x, z) around the y axis, from +x through +z, in
/// [0, 2π), as POV-Ray's image maps measure it (`r` = √(x² + z²)).
fn around_y(x: f64, z: f64, r: f64) -> f64 {
    if z == 0.0 {
        if x > 0.0 {
            0.0
        } else {
            PI
        }
    } else {
        let t = (x / r).clamp(-1.0, 1.0).acos();
        if z < 0.0 {
            TAU - t
        } else {
            t
        }
    }
}

/// The continuous pixel position (column, row from the top) of point `p`,
/// or None where a `once` image (or a degenerate point) leaves the map.
pub fn pixel_position(map: &ImageMap, p: DVec3) -> Option<(f64, f64)> {
    let img = &map.image;
    let (w, h) = (img.width as f64, img.height as f64);
    let (ww, hh) = (w * map.repeat[0], h * map.repeat[1]);
    let (u, v) = match map.map_type {
        MapType::Planar => {
            if map.once && !((0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y)) {
                return None;
            }
            ((p.x * ww) % ww, (p.y * hh) % hh)
        }
        MapType::Spherical => {
            let len = p.length();
            if len == 0.0 {
                return None;
            }
            let q = p / len;
            let phi = 0.5 + q.y.clamp(-1.0, 1.0).asin() / PI;
            let r = (q.x * q.x + q.z * q.z).sqrt();
            let theta = if r == 0.0 { 0.0 } else { around_y(q.x, q.z, r) };
            (theta / TAU * ww, phi * hh)
        }
        MapType::Cylindrical => {
            if map.once && !(0.0..=1.0).contains(&p.y) {
                return None;
            }
            let v = (p.y * hh) % hh;
            let len = p.length();
            if len == 0.0 {
                return None;
            }
            let (x, z) = (p.x / len, p.z / len);
            let r = (x * x + z * z).sqrt();
            if r == 0.0 {
                return None;
            }
            (around_y(x, z, r) / TAU * ww, v)
        }
        MapType::Torus => {
            let r = (p.x * p.x + p.z * p.z).sqrt();
            if r == 0.0 {
                return None;
            }
            let theta = around_y(p.x, p.z, r);
            let xp = r - 1.0;
            let mut phi = (-xp / (xp * xp + p.y * p.y).sqrt()).clamp(-1.0, 1.0).acos();
            if p.y > 0.0 {
                phi = TAU - phi;
            }
            (theta / TAU * ww, phi / TAU * hh)
        }
    };
    let mut xc = u - map.offset[0] * w + EPS;
    let mut yc = v - map.offset[1] * h + EPS;
    if map.once && !((0.0..=1.0).contains(&(xc / w)) && (0.0..=1.0).contains(&(yc / h))) {
        return None;
    }
    xc -= (xc / w).trunc() * w;
    yc -= (yc / h).trunc() * h;
    yc = h - yc;
    if xc < 0.0 {
        xc += w;
    } else if xc >= w {
        xc -= w;
    }
    if yc < 0.0 {
        yc += h;
    } else if yc >= h {
        yc -= h;
    }
    Some((xc, yc))
}

/// The pixel index of a (possibly out-of-range) column and row: wrapped,
/// or clamped to the edge for `once` images.
fn pixel_index(img: &ImageData, once: bool, mut x: f64, mut y: f64) -> usize {
    let (w, h) = (img.width as f64, img.height as f64);
    if once {
        x = x.clamp(0.0, w - 1.0);
        y = y.clamp(0.0, h - 1.0);
    } else {
        while x < 0.0 {
            x += w;
        }
        while x >= w {
            x -= w;
        }
        while y < 0.0 {
            y += h;
        }
        while y >= h {
            y -= h;
        }
    }
    y as usize * img.width + x as usize
}

/// A pixel's colour and palette index.
fn texel(img: &ImageData, once: bool, x: f64, y: f64) -> (Rgbft, f64) {
    let i = pixel_index(img, once, x, y);
    let ix = img.indices.as_ref().map_or(0.0, |v| v[i] as f64);
    (img.colours[i], ix)
}

/// The (interpolated) colour and index at continuous position (xc, yc).
pub fn sample(map: &ImageMap, xc: f64, yc: f64) -> (Rgbft, f64) {
    let img = &map.image;
    if map.interpolate == 0 {
        return texel(img, map.once, xc.trunc(), yc.trunc());
    }
    let (x, y) = (xc + 0.5, yc + 0.5);
    let (ix, iy) = (x.trunc(), y.trunc());
    let (p, q) = (x - ix, y - iy);
    let mut acc = [0.0f64; 5];
    let mut index = 0.0;
    let mut add = |cx: f64, cy: f64, weight: f64| {
        let (c, i) = texel(img, map.once, cx, cy);
        for (a, v) in acc.iter_mut().zip(c.to_array()) {
            *a += weight * v as f64;
        }
        index += weight * i;
    };
    match map.interpolate {
        2 => {
            add(ix, iy, p * q);
            add(ix - 1.0, iy, (1.0 - p) * q);
            add(ix, iy - 1.0, p * (1.0 - q));
            add(ix - 1.0, iy - 1.0, (1.0 - p) * (1.0 - q));
        }
        3 => {
            let weights = |t: f64| {
                let r = 1.0 - t;
                [
                    -0.5 * t * r * r,
                    0.5 * r * (r * (3.0 * t + 1.0) + 1.0),
                    0.5 * t * (t * (3.0 * r + 1.0) + 1.0),
                    -0.5 * r * t * t,
                ]
            };
            let (wx, wy) = (weights(p), weights(q));
            for (j, wyj) in wy.iter().enumerate() {
                for (i, wxi) in wx.iter().enumerate() {
                    add(ix - 2.0 + i as f64, iy - 2.0 + j as f64, wxi * wyj);
                }
            }
        }
        _ => {
            let d = [
                1.0 / ((1.0 - p) * (1.0 - p) + (1.0 - q) * (1.0 - q)),
                1.0 / (p * p + (1.0 - q) * (1.0 - q)),
                1.0 / ((1.0 - p) * (1.0 - p) + q * q),
                1.0 / (p * p + q * q),
            ];
            let sum: f64 = d.iter().sum();
            add(ix, iy, d[0] / sum);
            add(ix - 1.0, iy, d[1] / sum);
            add(ix, iy - 1.0, d[2] / sum);
            add(ix - 1.0, iy - 1.0, d[3] / sum);
        }
    }
    let c = Rgbft::new(
        acc[0] as f32,
        acc[1] as f32,
        acc[2] as f32,
        acc[3] as f32,
        acc[4] as f32,
    );
    (c, index.trunc())
}

/// Undoes premultiplied alpha after sampling.
fn unpremultiply(map: &ImageMap, c: Rgbft) -> Rgbft {
    let alpha = 1.0 - c.t;
    if !map.premultiplied || alpha as f64 <= EPS {
        return c;
    }
    Rgbft::new(c.r / alpha, c.g / alpha, c.b / alpha, c.f, c.t)
}

/// The `image_map` pigment's colour at pattern-space point `p`.
pub fn colour(map: &ImageMap, p: DVec3) -> Rgbft {
    match pixel_position(map, p) {
        Some((x, y)) => unpremultiply(map, sample(map, x, y).0),
        None => CLEAR,
    }
}

/// POV-Ray's grey of a colour, in float.
fn grey(c: Rgbft) -> f32 {
    GREY_WEIGHTS[0] * c.r + GREY_WEIGHTS[1] * c.g + GREY_WEIGHTS[2] * c.b
}

/// `material_map`'s texture number at `p` among `count` textures: the
/// palette index of the pixel (0 off a `once` image); indices past the
/// last texture use the last (as POV-Ray 3.7 renders them).
pub fn material_index(map: &ImageMap, p: DVec3, count: usize) -> usize {
    let index = match pixel_position(map, p) {
        Some((x, y)) => texel(&map.image, map.once, x.trunc(), y.trunc()).1 as usize,
        None => 0,
    };
    index.min(count.saturating_sub(1))
}

/// `image_pattern`'s value at `p`: the grey, or with `use_alpha` the
/// transparency (red when the image has none); 0 off a `once` image.
pub fn pattern_value(map: &ImageMap, p: DVec3) -> f64 {
    let Some((x, y)) = pixel_position(map, p) else {
        return 0.0;
    };
    let c = unpremultiply(map, sample(map, x, y).0);
    let v = if map.use_alpha {
        if map.image.has_alpha {
            c.t
        } else {
            c.r
        }
    } else {
        grey(c)
    };
    (v as f64).clamp(0.0, 1.0)
}

/// The height a bump map reads at a position: grey, or palette index.
fn bump_height(map: &ImageMap, x: f64, y: f64, amount: f64) -> f64 {
    let (c, index) = sample(map, x, y);
    if map.use_index && map.image.indices.is_some() {
        amount * index
    } else {
        amount * grey(c) as f64
    }
}

/// `bump_map`: the normal `n` tilted by the image's height differences
/// at `p`; unchanged off a `once` image.
pub fn bump(map: &ImageMap, p: DVec3, n: DVec3, amount: f64) -> DVec3 {
    let Some((x, y)) = pixel_position(map, p) else {
        return n;
    };
    let (w, h) = (map.image.width as f64, map.image.height as f64);
    let wrap = |v: f64, size: f64| {
        if v < 0.0 {
            v + size
        } else if v >= size {
            v - size
        } else {
            v
        }
    };
    let (xl, xr, yd) = (wrap(x - 1.0, w), wrap(x + 1.0, w), wrap(y + 1.0, h));
    let h0 = bump_height(map, x, y, amount);
    let hl = bump_height(map, xl, yd, amount);
    let hr = bump_height(map, xr, yd, amount);
    let bn = DVec3::new(hl - hr, 2.0, 2.0 * h0 - hl - hr).normalize();
    let mut ex = n.cross(DVec3::Y);
    let ey;
    if ex.length() < EPS {
        ey = if (n.y - 1.0).abs() < EPS { DVec3::Y } else { -DVec3::Y };
        ex = DVec3::X;
    } else {
        ey = n;
        ex /= ex.length();
    }
    let ez = ex.cross(ey).normalize();
    bn.x * ex + bn.y * ey - bn.z * ez
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    /// A 4×2 image whose pixels encode their column (red) and row (green).
    fn probe(once: bool) -> ImageMap {
        let mut colours = Vec::new();
        for row in 0..2 {
            for col in 0..4 {
                colours.push(Rgbft::new(col as f32, row as f32, 0.0, 0.0, 0.0));
            }
        }
        let image = Arc::new(ImageData {
            width: 4,
            height: 2,
            colours,
            indices: None,
            has_alpha: false,
        });
        ImageMap {
            once,
            ..ImageMap::new(image)
        }
    }

    fn at(map: &ImageMap, x: f64, y: f64) -> (i32, i32) {
        let c = colour(map, DVec3::new(x, y, 0.0));
        (c.r as i32, c.g as i32)
    }

    #[test]
    fn planar_maps_put_the_top_row_at_y_one() {
        let m = probe(false);
        assert_eq!(at(&m, 0.1, 0.9), (0, 0));
        assert_eq!(at(&m, 0.9, 0.1), (3, 1));
        // y = 0 and y = 1 both show the bottom row; the upper pixel wins at k/h.
        assert_eq!(at(&m, 0.3, 0.0), (1, 1));
        assert_eq!(at(&m, 0.3, 1.0), (1, 1));
        assert_eq!(at(&m, 0.3, 0.5), (1, 0));
        // x = k/w lands in column k; negative coordinates repeat.
        assert_eq!(at(&m, 0.25, 0.2), (1, 1));
        assert_eq!(at(&m, -0.25, 0.2), (3, 1));
    }

    #[test]
    fn once_images_are_clear_outside() {
        let m = probe(true);
        assert_eq!(colour(&m, DVec3::new(1.5, 0.5, 0.0)), CLEAR);
        assert_eq!(at(&m, 0.6, 0.6), (2, 0));
    }

    #[test]
    fn bilinear_interpolation_returns_pixel_centres_exactly() {
        let mut m = probe(false);
        m.interpolate = 2;
        // Centre of column 2, row 0: x = 2.5/4, y = 1 − 0.5/2.
        let c = colour(&m, DVec3::new(2.5 / 4.0, 0.75, 0.0));
        assert!((c.r - 2.0).abs() < 1e-6 && c.g.abs() < 1e-6, "{c:?}");
    }
}
