//! TrueType fonts for `text` objects, read the way POV-Ray 3.7.0 reads them:
//! a minimal table reader (cmap, glyf with composites, loca, hmtx, kern)
//! with POV-Ray's quirks kept, the contour walk that turns points into
//! lines and quadratic Béziers, and the glyph placement along the string
//! (advance widths, side bearings, kerning, the user's offset).
//!
//! A general font library is not used because POV-Ray's results depend on
//! details such a library does differently: the cmap subtable is chosen by
//! platform only, empty glyphs show the next glyph's outline, the header box
//! is widened with every point, kerning takes its coverage from the first
//! subtable, and so on.

use rovray_scene::glam::{DVec2, DVec3};
use rovray_scene::{Glyph, GlyphSegment};
use std::sync::Arc;

/// The error POV-Ray gives for a file that is not a TrueType font.
const BAD_FONT: &str = "Cannot read TrueType font.";

/// The error POV-Ray gives when a read goes past the end of the file.
const BAD_READ: &str = "Cannot access data in file.";

/// Only this many entries of the table directory are looked at.
const MAX_TABLES: usize = 40;

/// Composite glyphs nest at most this deep (a guard against looping fonts).
const MAX_COMPOSITE_DEPTH: u32 = 16;

/// The box of every glyph reaches this far beyond the two caps.
const BOX_TOLERANCE: f64 = 1e-6;

/// `global_settings { charset }`: which cmap platforms are preferred.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Charset {
    /// `ascii` (the default): Macintosh first.
    #[default]
    Ascii,
    /// `utf8`: Unicode first.
    Utf8,
    /// `sys`: as `utf8`.
    Sys,
}

impl Charset {
    /// The platform IDs tried in order (specific IDs are never compared).
    fn platforms(self) -> [u16; 4] {
        match self {
            Charset::Ascii => [1, 3, 0, 3],
            Charset::Utf8 | Charset::Sys => [0, 3, 1, 3],
        }
    }
}

/// The file of a built-in font, `internal N`: 1 timrom, 2 cyrvetic,
/// 3 crystal, anything else povlogo (the shipped files are byte-identical).
pub fn internal_font_file(n: i64) -> &'static str {
    match n {
        1 => "timrom.ttf",
        2 => "cyrvetic.ttf",
        3 => "crystal.ttf",
        _ => "povlogo.ttf",
    }
}

/// The names tried for a font file name, in POV-Ray's order: the name as
/// written first when it ends in `.ttf`/`.TTF`, else last.
pub fn font_file_candidates(name: &str) -> Vec<String> {
    if name.ends_with(".ttf") || name.ends_with(".TTF") {
        vec![name.to_string(), format!("{name}.ttf"), format!("{name}.TTF")]
    } else {
        vec![format!("{name}.ttf"), format!("{name}.TTF"), name.to_string()]
    }
}

/// Lays out `text` in the font whose file contents are `font_bytes`: one
/// glyph per character with the translation that places it (the glyph's
/// own transformation, before the text object's). Glyphs shared by several
/// characters are shared here too.
pub fn layout_text(
    font_bytes: &[u8],
    text: &str,
    thickness: f64,
    offset: DVec3,
    charset: Charset,
) -> Result<Vec<(Arc<Glyph>, DVec3)>, String> {
    let font = Font::read(font_bytes)?;
    let f = 1.0 / font.units_per_em as f64;
    let mut cache: Vec<Cached> = Vec::new();
    let mut out = Vec::new();
    let mut pen = DVec3::ZERO;
    let mut previous: u16 = 0;
    for (i, ch) in text.chars().enumerate() {
        // Strings are UCS-2 in POV-Ray.
        let code = u32::from(ch) & 0xFFFF;
        let entry = font.glyph_for(code, thickness, charset, &mut cache)?;
        let (advance, lsb) = font.h_metrics(entry.metrics)?;
        let (advance, lsb, xmin) = (advance as i32, lsb as i32, entry.xmin as i32);
        let translation = if i == 0 {
            let t = DVec3::new(-(xmin as f64) * f, 0.0, 0.0);
            pen.x = (advance - lsb) as f64 * f;
            t
        } else {
            let (kx, ky) = font.kerning(previous, entry.metrics);
            let (kx, ky) = (kx as i32, ky as i32);
            let t = DVec3::new(pen.x + (lsb - xmin + kx) as f64 * f, pen.y + ky as f64 * f, 0.0);
            pen.x += (advance + kx) as f64 * f;
            t
        };
        // The z part accumulates but is never used.
        pen += offset;
        previous = entry.index;
        out.push((entry.glyph.clone(), translation));
    }
    Ok(out)
}

/// A glyph already built for this text, found again by character code or
/// by glyph index.
#[derive(Clone)]
struct Cached {
    code: u32,
    index: u16,
    metrics: u16,
    /// Header xMin (widened) in font units, for placement.
    xmin: i16,
    glyph: Arc<Glyph>,
}

/// Big-endian reads with POV-Ray's error for anything out of the file.
#[derive(Clone, Copy)]
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&self, at: usize) -> Result<u8, String> {
        self.0.get(at).copied().ok_or_else(|| BAD_READ.to_string())
    }

    fn u16(&self, at: usize) -> Result<u16, String> {
        Ok(u16::from_be_bytes([self.u8(at)?, self.u8(at + 1)?]))
    }

    fn i16(&self, at: usize) -> Result<i16, String> {
        Ok(self.u16(at)? as i16)
    }

    fn u32(&self, at: usize) -> Result<u32, String> {
        Ok(u32::from_be_bytes([
            self.u8(at)?,
            self.u8(at + 1)?,
            self.u8(at + 2)?,
            self.u8(at + 3)?,
        ]))
    }
}

/// A sequential reader over the file.
struct Cursor<'a> {
    bytes: Bytes<'a>,
    pos: usize,
}

impl Cursor<'_> {
    fn u8(&mut self) -> Result<u8, String> {
        let v = self.bytes.u8(self.pos)?;
        self.pos += 1;
        Ok(v)
    }

    fn u16(&mut self) -> Result<u16, String> {
        let v = self.bytes.u16(self.pos)?;
        self.pos += 2;
        Ok(v)
    }

    fn i16(&mut self) -> Result<i16, String> {
        Ok(self.u16()? as i16)
    }

    /// An F2Dot14 fixed-point value.
    fn f2dot14(&mut self) -> Result<f64, String> {
        Ok(self.i16()? as f64 / 16384.0)
    }
}

/// One kerning subtable: its coverage word and its (left, right, value)
/// pairs (none unless it is format 0).
struct KernTable {
    coverage: u16,
    pairs: Vec<(u16, u16, i16)>,
}

/// The tables POV-Ray uses, located.
struct Font<'a> {
    bytes: Bytes<'a>,
    units_per_em: u16,
    num_glyphs: u16,
    /// Absolute offset of each glyph's data (numGlyphs entries only).
    loca: Vec<usize>,
    /// (platform ID, absolute offset) of each cmap subtable in file order.
    cmaps: Vec<(u16, usize)>,
    hmtx: usize,
    num_h_metrics: u16,
    kern: Vec<KernTable>,
}

/// A glyph outline as read: header box in font units, contours of
/// (point in ems, on-curve) and the glyph whose metrics it uses.
struct RawGlyph {
    xmin: i16,
    ymin: i16,
    xmax: i16,
    ymax: i16,
    contours: Vec<Vec<(DVec2, bool)>>,
    metrics: u16,
}

impl<'a> Font<'a> {
    /// Reads the table directory and the tables' fixed parts.
    fn read(data: &'a [u8]) -> Result<Font<'a>, String> {
        let b = Bytes(data);
        // A collection: use its first font.
        let start = if data.starts_with(b"ttcf") {
            b.u32(12)? as usize
        } else {
            0
        };
        let num_tables = b.u16(start + 4)? as usize;
        let mut tables: [Option<usize>; 8] = [None; 8];
        const TAGS: [&[u8; 4]; 8] = [b"cmap", b"glyf", b"head", b"loca", b"maxp", b"kern", b"hhea", b"hmtx"];
        for i in 0..num_tables.min(MAX_TABLES) {
            let entry = start + 12 + 16 * i;
            let tag = [b.u8(entry)?, b.u8(entry + 1)?, b.u8(entry + 2)?, b.u8(entry + 3)?];
            if let Some(k) = TAGS.iter().position(|t| **t == tag) {
                tables[k] = Some(b.u32(entry + 8)? as usize);
            }
        }
        let need = |k: usize| tables[k].ok_or_else(|| BAD_FONT.to_string());
        let (cmap, glyf, head, loca_at, maxp, hhea, hmtx) =
            (need(0)?, need(1)?, need(2)?, need(3)?, need(4)?, need(6)?, need(7)?);

        if b.u32(head + 12)? != 0x5F0F_3CF5 {
            return Err(BAD_FONT.into());
        }
        let units_per_em = b.u16(head + 18)?;
        if units_per_em == 0 {
            return Err(BAD_FONT.into());
        }
        let long_loca = b.i16(head + 50)? != 0;
        let num_glyphs = b.u16(maxp + 4)?;
        let mut loca = Vec::with_capacity(num_glyphs as usize);
        for g in 0..num_glyphs as usize {
            let off = if long_loca {
                b.u32(loca_at + 4 * g)? as usize
            } else {
                b.u16(loca_at + 2 * g)? as usize * 2
            };
            loca.push(glyf + off);
        }
        let num_h_metrics = b.u16(hhea + 34)?;

        let n = b.u16(cmap + 2)? as usize;
        let mut cmaps = Vec::with_capacity(n);
        for i in 0..n {
            let e = cmap + 4 + 8 * i;
            cmaps.push((b.u16(e)?, cmap + b.u32(e + 4)? as usize));
        }

        let mut kern = Vec::new();
        if let Some(k) = tables[5] {
            let mut c = Cursor { bytes: b, pos: k + 2 };
            let n = c.u16()?;
            for _ in 0..n {
                let _version = c.u16()?;
                let length = c.u16()? as usize;
                let coverage = c.u16()?;
                let mut pairs = Vec::new();
                if coverage >> 8 == 0 {
                    let n_pairs = c.u16()?;
                    c.pos += 6;
                    for _ in 0..n_pairs {
                        pairs.push((c.u16()?, c.u16()?, c.i16()?));
                    }
                } else {
                    c.pos += length.saturating_sub(6);
                }
                kern.push(KernTable { coverage, pairs });
            }
        }

        Ok(Font {
            bytes: b,
            units_per_em,
            num_glyphs,
            loca,
            cmaps,
            hmtx,
            num_h_metrics,
            kern,
        })
    }

    /// The glyph index of a character code: the first cmap subtable of a
    /// preferred platform with a format POV-Ray reads decides, even when it
    /// answers 0; no candidate at all gives 0.
    fn glyph_index(&self, code: u32, charset: Charset) -> Result<u16, String> {
        for platform in charset.platforms() {
            for &(p, at) in &self.cmaps {
                if p != platform {
                    continue;
                }
                match self.bytes.u16(at)? {
                    0 => {
                        // No range check: codes above 255 read on past the
                        // table (an error only past the end of the file).
                        return Ok(self.bytes.u8(at + 6 + code as usize)? as u16);
                    }
                    4 => {
                        let g = self.format4(at, code)?;
                        if g == 0 && code < 0x100 {
                            return self.format4(at, code + 0xF000);
                        }
                        return Ok(g);
                    }
                    6 => {
                        let first = self.bytes.u16(at + 6)? as u32;
                        let count = self.bytes.u16(at + 8)? as u32;
                        if code >= first && code < first + count {
                            return self.bytes.u16(at + 10 + 2 * (code - first) as usize);
                        }
                        return Ok(0);
                    }
                    _ => continue,
                }
            }
        }
        Ok(0)
    }

    /// A format 4 (segment mapping) lookup: the first segment whose end is
    /// not below the code decides.
    fn format4(&self, at: usize, code: u32) -> Result<u16, String> {
        let b = self.bytes;
        let seg_x2 = b.u16(at + 6)? as usize;
        let ends = at + 14;
        let starts = ends + seg_x2 + 2;
        let deltas = starts + seg_x2;
        let ranges = deltas + seg_x2;
        for i in 0..seg_x2 / 2 {
            if code > b.u16(ends + 2 * i)? as u32 {
                continue;
            }
            let start = b.u16(starts + 2 * i)? as u32;
            if code < start {
                return Ok(0);
            }
            let delta = b.u16(deltas + 2 * i)? as u32;
            let range = b.u16(ranges + 2 * i)? as usize;
            if range == 0 {
                return Ok(code.wrapping_add(delta) as u16);
            }
            let g = b.u16(ranges + 2 * i + range + 2 * (code - start) as usize)? as u32;
            return Ok(if g == 0 { 0 } else { g.wrapping_add(delta) as u16 });
        }
        Ok(0)
    }

    /// Advance width and left side bearing of glyph `g`.
    fn h_metrics(&self, g: u16) -> Result<(u16, i16), String> {
        let (n, g) = (self.num_h_metrics as usize, g as usize);
        if n == 0 {
            return Err(BAD_FONT.into());
        }
        if g < n {
            Ok((
                self.bytes.u16(self.hmtx + 4 * g)?,
                self.bytes.i16(self.hmtx + 4 * g + 2)?,
            ))
        } else {
            Ok((
                self.bytes.u16(self.hmtx + 4 * (n - 1))?,
                self.bytes.i16(self.hmtx + 4 * n + 2 * (g - n))?,
            ))
        }
    }

    /// Horizontal and cross-stream kerning between glyph index `left` and
    /// metrics index `right`, in font units, never below −1 em.
    fn kerning(&self, left: u16, right: u16) -> (i16, i16) {
        let (mut kx, mut ky) = (0i16, 0i16);
        let lowest = (self.units_per_em as i32).wrapping_neg() as i16;
        let (mut min_x, mut min_y) = (lowest, lowest);
        // POV-Ray reads the coverage of the first subtable for every one.
        let coverage = self.kern.first().map_or(0, |t| t.coverage);
        for table in &self.kern {
            if coverage & 0x1 == 0 {
                continue;
            }
            for &(l, r, value) in &table.pairs {
                if l == left && r == right {
                    if coverage & 0x2 != 0 {
                        if coverage & 0x4 != 0 {
                            min_y = value;
                        } else {
                            min_x = value;
                        }
                    } else if coverage & 0x4 != 0 {
                        if value as u16 == 0x8000 {
                            ky = 0;
                        } else if coverage & 0x8 != 0 {
                            ky = value;
                        } else {
                            ky = ky.wrapping_add(value);
                        }
                    } else if coverage & 0x8 != 0 {
                        kx = value;
                    } else {
                        kx = kx.wrapping_add(value);
                    }
                    break;
                }
                if l > left {
                    break;
                }
            }
        }
        (kx.max(min_x), ky.max(min_y))
    }

    /// The glyph of a character, from the cache (by code, then by index)
    /// or built.
    fn glyph_for(
        &self,
        code: u32,
        thickness: f64,
        charset: Charset,
        cache: &mut Vec<Cached>,
    ) -> Result<Cached, String> {
        if let Some(c) = cache.iter().find(|c| c.code == code) {
            return Ok(c.clone());
        }
        let index = self.glyph_index(code, charset)?;
        if let Some(c) = cache.iter().find(|c| c.index == index) {
            return Ok(c.clone());
        }
        let raw = if code == 32 {
            // A space is never read from glyf.
            RawGlyph {
                xmin: 0,
                ymin: 0,
                xmax: 0,
                ymax: 0,
                contours: Vec::new(),
                metrics: index,
            }
        } else {
            self.outline(index, 0)?
        };
        let entry = Cached {
            code,
            index,
            metrics: raw.metrics,
            xmin: raw.xmin,
            glyph: Arc::new(self.build(&raw, thickness)),
        };
        cache.push(entry.clone());
        Ok(entry)
    }

    /// Reads glyph `g`'s header and points. An empty glyph is read at its
    /// offset all the same, where the next non-empty glyph's data are.
    fn outline(&self, g: u16, depth: u32) -> Result<RawGlyph, String> {
        // POV-Ray reads past its loca array for such indices and then fails
        // reading the file.
        if g >= self.num_glyphs || depth > MAX_COMPOSITE_DEPTH {
            return Err(BAD_READ.into());
        }
        let mut c = Cursor {
            bytes: self.bytes,
            pos: self.loca[g as usize],
        };
        let n = c.i16()?;
        let mut raw = RawGlyph {
            xmin: c.i16()?,
            ymin: c.i16()?,
            xmax: c.i16()?,
            ymax: c.i16()?,
            contours: Vec::new(),
            metrics: g,
        };
        if n >= 0 {
            self.simple(&mut c, n as usize, &mut raw)?;
        } else {
            self.composite(&mut c, depth, &mut raw)?;
        }
        Ok(raw)
    }

    /// The points of a simple glyph; the header box grows to hold them all.
    fn simple(&self, c: &mut Cursor<'_>, n: usize, raw: &mut RawGlyph) -> Result<(), String> {
        if n == 0 {
            return Ok(());
        }
        let mut ends = Vec::with_capacity(n);
        for _ in 0..n {
            ends.push(c.u16()? as usize);
        }
        let instructions = c.u16()? as usize;
        c.pos += instructions;
        let count = ends[n - 1] + 1;
        let mut flags = Vec::with_capacity(count);
        while flags.len() < count {
            let flag = c.u8()?;
            flags.push(flag);
            if flag & 0x08 != 0 {
                let repeat = c.u8()?;
                for _ in 0..repeat {
                    if flags.len() < count {
                        flags.push(flag);
                    }
                }
            }
        }
        let xs = read_coordinates(c, &flags, 0x02, 0x10)?;
        let ys = read_coordinates(c, &flags, 0x04, 0x20)?;
        let upem = self.units_per_em as f64;
        let mut points = Vec::with_capacity(count);
        for i in 0..count {
            let (x, y) = (xs[i], ys[i]);
            raw.xmin = raw.xmin.min(x as i16);
            raw.ymin = raw.ymin.min(y as i16);
            raw.xmax = raw.xmax.max(x as i16);
            raw.ymax = raw.ymax.max(y as i16);
            points.push((DVec2::new(x as f64 / upem, y as f64 / upem), flags[i] & 0x01 != 0));
        }
        let mut first = 0;
        for &end in &ends {
            if end >= first && end < count {
                raw.contours.push(points[first..=end].to_vec());
            }
            first = first.max(end + 1);
        }
        Ok(())
    }

    /// The components of a composite glyph, placed and appended. The header
    /// box is then "widened" with points in ems against font units, as
    /// POV-Ray does.
    fn composite(&self, c: &mut Cursor<'_>, depth: u32, raw: &mut RawGlyph) -> Result<(), String> {
        let upem = self.units_per_em as f64;
        loop {
            let flags = c.u16()?;
            let index = c.u16()?;
            let (arg1, arg2) = if flags & 0x0001 != 0 {
                (c.i16()? as f64, c.i16()? as f64)
            } else {
                let w = c.u16()?;
                ((w >> 8) as f64, (w & 0xFF) as f64)
            };
            let (mut xscale, mut s01, mut s10, mut yscale) = (1.0, 0.0, 0.0, 1.0);
            if flags & 0x0008 != 0 {
                xscale = c.f2dot14()?;
                yscale = xscale;
            } else if flags & 0x0040 != 0 {
                xscale = c.f2dot14()?;
                yscale = c.f2dot14()?;
            } else if flags & 0x0080 != 0 {
                xscale = c.f2dot14()?;
                s01 = c.f2dot14()?;
                s10 = c.f2dot14()?;
                yscale = c.f2dot14()?;
            }
            if flags & 0x0002 != 0 {
                let (xoff, yoff) = (arg1 / upem, arg2 / upem);
                if flags & 0x0200 != 0 {
                    raw.metrics = index;
                }
                let part = self.outline(index, depth + 1)?;
                for contour in part.contours {
                    raw.contours.push(
                        contour
                            .into_iter()
                            .map(|(p, on)| {
                                let x = xscale * p.x + s01 * p.y + xoff;
                                let y = s10 * p.x + yscale * p.y + yoff;
                                (DVec2::new(x, y), on)
                            })
                            .collect(),
                    );
                }
            }
            if flags & 0x0020 == 0 {
                break;
            }
        }
        for contour in &raw.contours {
            for &(p, _) in contour {
                if p.x < raw.xmin as f64 {
                    raw.xmin = p.x as i16;
                }
                if p.y < raw.ymin as f64 {
                    raw.ymin = p.y as i16;
                }
                if p.x > raw.xmax as f64 {
                    raw.xmax = p.x as i16;
                }
                if p.y > raw.ymax as f64 {
                    raw.ymax = p.y as i16;
                }
            }
        }
        Ok(())
    }

    /// The renderer's glyph: the contour walk and the scaled box.
    fn build(&self, raw: &RawGlyph, thickness: f64) -> Glyph {
        let f = 1.0 / self.units_per_em as f64;
        let mut segments = Vec::new();
        for contour in &raw.contours {
            walk_contour(contour, &mut segments);
        }
        let (z0, z1) = (thickness.min(0.0), thickness.max(0.0));
        Glyph {
            segments,
            thickness,
            min: DVec3::new(raw.xmin as f64 * f, raw.ymin as f64 * f, z0 - BOX_TOLERANCE),
            max: DVec3::new(raw.xmax as f64 * f, raw.ymax as f64 * f, z1 + BOX_TOLERANCE),
        }
    }
}

/// One coordinate of every point: a byte whose sign is in the `same` bit
/// when the `short` bit is set, else no change when `same` is set, else a
/// signed word; deltas accumulate.
fn read_coordinates(c: &mut Cursor<'_>, flags: &[u8], short: u8, same: u8) -> Result<Vec<i32>, String> {
    let mut v = 0i32;
    let mut out = Vec::with_capacity(flags.len());
    for &flag in flags {
        if flag & short != 0 {
            let d = c.u8()? as i32;
            v += if flag & same != 0 { d } else { -d };
        } else if flag & same == 0 {
            v += c.i16()? as i32;
        }
        out.push(v);
    }
    Ok(out)
}

/// POV-Ray's walk over one contour (closed by a copy of its first point):
/// point 0 is taken as on-curve whatever its flag; an on-curve point ends a
/// line, an off-curve one is the control of a quadratic that ends at the
/// next point, or at the implied midpoint when that is off-curve too.
fn walk_contour(points: &[(DVec2, bool)], out: &mut Vec<GlyphSegment>) {
    let count = points.len();
    if count == 0 {
        return;
    }
    let at = |j: usize| points[if j == count { 0 } else { j }];
    let mut start = points[0].0;
    for j in 1..=count {
        let (p, on) = at(j);
        if on {
            // Zero-length lines (after a curve ending on this point) are
            // never hit nor crossed, so they are left out.
            if p != start {
                out.push(GlyphSegment::Line { start, end: p });
            }
            start = p;
        } else {
            let end = if j == count {
                points[0].0
            } else {
                let (q, q_on) = at(j + 1);
                if q_on {
                    q
                } else {
                    (p + q) * 0.5
                }
            };
            out.push(GlyphSegment::Quad { start, control: p, end });
            start = end;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn font(name: &str) -> Option<Vec<u8>> {
        std::fs::read(format!("/usr/share/povray-3.7/include/{name}")).ok()
    }

    #[test]
    fn walk_closes_contours_and_inserts_implied_points() {
        let p = |x: f64, y: f64, on: bool| (DVec2::new(x, y), on);
        let mut out = Vec::new();
        walk_contour(
            &[
                p(0.0, 0.0, true),
                p(1.0, 0.0, false),
                p(1.0, 1.0, false),
                p(0.0, 1.0, true),
            ],
            &mut out,
        );
        assert_eq!(
            out,
            vec![
                GlyphSegment::Quad {
                    start: DVec2::new(0.0, 0.0),
                    control: DVec2::new(1.0, 0.0),
                    end: DVec2::new(1.0, 0.5),
                },
                GlyphSegment::Quad {
                    start: DVec2::new(1.0, 0.5),
                    control: DVec2::new(1.0, 1.0),
                    end: DVec2::new(0.0, 1.0),
                },
                GlyphSegment::Line {
                    start: DVec2::new(0.0, 1.0),
                    end: DVec2::new(0.0, 0.0),
                },
            ]
        );
    }

    #[test]
    fn timrom_av_is_placed_like_povray() {
        let Some(bytes) = font("timrom.ttf") else { return };
        let g = layout_text(&bytes, "AV", 1.0, DVec3::ZERO, Charset::Ascii).unwrap();
        assert_eq!(g.len(), 2);
        // A: file box 6..736, points reach 742; placed at x = -0.006.
        assert!((g[0].1.x + 0.006).abs() < 1e-12);
        assert!((g[0].0.max.x - 0.742).abs() < 1e-12);
        // V: pen 0.744, kerning -187.
        assert!((g[1].1.x - 0.557).abs() < 1e-12);
        assert!((g[1].0.max.x + g[1].1.x - 1.278).abs() < 1e-12);
        assert!((g[1].0.min.y + 0.016).abs() < 1e-12);
    }

    #[test]
    fn offsets_move_later_glyphs_but_never_in_z() {
        let Some(bytes) = font("timrom.ttf") else { return };
        let g = layout_text(&bytes, "AV", 1.0, DVec3::new(0.1, 0.2, 0.3), Charset::Ascii).unwrap();
        assert!((g[1].0.max.x + g[1].1.x - 1.378).abs() < 1e-12);
        assert!((g[1].0.max.y + g[1].1.y - 0.880).abs() < 1e-12);
        assert_eq!(g[1].1.z, 0.0);
    }

    #[test]
    fn missing_characters_are_glyph_zero_and_spaces_are_empty() {
        let Some(bytes) = font("timrom.ttf") else { return };
        let g = layout_text(&bytes, "\u{1} ", 1.0, DVec3::ZERO, Charset::Ascii).unwrap();
        assert!((g[0].0.max.x + g[0].1.x - 0.466).abs() < 1e-9);
        assert!((g[0].0.max.y - 0.618).abs() < 1e-9);
        assert!(g[1].0.segments.is_empty());
        assert_eq!((g[1].0.min.x, g[1].0.max.x), (0.0, 0.0));
    }

    #[test]
    fn empty_glyphs_show_the_next_outline() {
        let Some(bytes) = font("crystal.ttf") else { return };
        let g = layout_text(&bytes, "\t", 1.0, DVec3::ZERO, Charset::Ascii).unwrap();
        let glyph = &g[0].0;
        assert!(!glyph.segments.is_empty());
        // Glyph 4's box, placed at x = 0 (POV-Ray's extents include the tiny rotation).
        assert!((g[0].1.x + glyph.min.x).abs() < 1e-12);
        assert!((glyph.max.x - glyph.min.x - 0.10939).abs() < 1e-4);
        assert!((glyph.min.y + 0.00197).abs() < 1e-4);
        assert!((glyph.max.y - 0.68506).abs() < 1e-4);
    }
}
