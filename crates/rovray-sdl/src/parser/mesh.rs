//! `triangle`, `smooth_triangle`, `mesh`, `mesh2` and `polygon`. Meshes
//! are precomputed as POV-Ray does while parsing: points and normals in
//! single precision, shared by hashing (mesh) or as listed (mesh2).

use super::stream::{ItemEnd, Tok};
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rayon::prelude::*;
use rovray_scene::glam::{DVec3, Vec3};
use rovray_scene::{mesh_triangle_frame, MeshData, MeshTriangle, Object, Shape, Texture, Transform, TriangleCorners};
use std::collections::HashMap;
use std::sync::Arc;

/// Builds the shared lists of a `mesh`: entries closer than 1e-10 in every
/// component are merged, keeping the first value seen.
#[derive(Default)]
struct Lists {
    data: MeshData,
    vertex_index: HashMap<[i64; 3], Vec<u32>>,
    normal_index: HashMap<[i64; 3], Vec<u32>>,
    uv_index: HashMap<[i64; 2], Vec<u32>>,
    texture_index: Vec<(*const Texture, i32)>,
}

/// A hash key: the value's float components scaled as POV-Ray's mesh
/// hashing buckets them (close values land in the same or a neighbour bucket).
fn key3(v: Vec3) -> [i64; 3] {
    [(v.x * 1000.0) as i64, (v.y * 1000.0) as i64, (v.z * 1000.0) as i64]
}

fn near3(a: Vec3, b: Vec3) -> bool {
    (a.x as f64 - b.x as f64).abs() < 1e-10
        && (a.y as f64 - b.y as f64).abs() < 1e-10
        && (a.z as f64 - b.z as f64).abs() < 1e-10
}

impl Lists {
    fn find3(map: &mut HashMap<[i64; 3], Vec<u32>>, list: &mut Vec<Vec3>, v: Vec3) -> u32 {
        let k = key3(v);
        if let Some(ids) = map.get(&k) {
            if let Some(&i) = ids.iter().find(|&&i| near3(list[i as usize], v)) {
                return i;
            }
        }
        list.push(v);
        let i = list.len() as u32 - 1;
        map.entry(k).or_default().push(i);
        i
    }

    fn vertex(&mut self, v: DVec3) -> u32 {
        Self::find3(&mut self.vertex_index, &mut self.data.vertices, v.as_vec3())
    }

    fn normal(&mut self, n: DVec3) -> u32 {
        Self::find3(&mut self.normal_index, &mut self.data.normals, n.as_vec3())
    }

    fn uv(&mut self, uv: [f64; 2]) -> u32 {
        let k = [(uv[0] * 1000.0) as i64, (uv[1] * 1000.0) as i64];
        if let Some(ids) = self.uv_index.get(&k) {
            let uvs = &self.data.uvs;
            if let Some(&i) = ids
                .iter()
                .find(|&&i| (uvs[i as usize][0] - uv[0]).abs() < 1e-10 && (uvs[i as usize][1] - uv[1]).abs() < 1e-10)
            {
                return i;
            }
        }
        self.data.uvs.push(uv);
        let i = self.data.uvs.len() as u32 - 1;
        self.uv_index.entry(k).or_default().push(i);
        i
    }

    fn texture(&mut self, t: &Arc<Texture>) -> i32 {
        let key = Arc::as_ptr(t);
        if let Some(&(_, i)) = self.texture_index.iter().find(|(k, _)| *k == key) {
            return i;
        }
        self.data.textures.push(t.clone());
        let i = self.data.textures.len() as i32 - 1;
        self.texture_index.push((key, i));
        i
    }
}

/// A mesh triangle from its precomputation.
#[allow(clippy::too_many_arguments)]
fn make_triangle(
    p: [u32; 3],
    n: [u32; 3],
    uv: [u32; 3],
    normal: u32,
    textures: [i32; 3],
    three: bool,
    smooth: bool,
    frame: &rovray_scene::TriangleFrame,
) -> (MeshTriangle, TriangleCorners) {
    let (mut p, mut n, mut uv, mut textures) = (p, n, uv, textures);
    if frame.swap {
        p.swap(0, 1);
        uv.swap(0, 1);
        if three {
            textures.swap(0, 1);
        }
        if smooth {
            n.swap(0, 1);
        }
    }
    let tri = MeshTriangle {
        p,
        normal,
        smooth,
        three_textures: three,
        dominant_axis: frame.dominant_axis,
        v_axis: frame.v_axis,
        distance: frame.distance as f32,
    };
    let corners = TriangleCorners {
        n,
        perp: frame.perp.as_vec3(),
        uv,
        textures,
    };
    (tri, corners)
}

/// Three mesh2 indices (vertex, uv or normal) from a vector: truncated as
/// POV-Ray truncates them, with negative and huge ones mapped to
/// `u32::MAX` so that the range checks reject them.
fn index_triple(v: DVec3) -> [u32; 3] {
    let index = |x: f64| {
        let i = x as i64;
        if (0..u32::MAX as i64).contains(&i) {
            i as u32
        } else {
            u32::MAX
        }
    };
    [index(v.x), index(v.y), index(v.z)]
}

/// How a mesh2 list's plain vector literals end and become items, for
/// the lists whose items may be taken straight from the tokens.
type PlainItems<T> = Option<(ItemEnd, fn([f64; 3]) -> T)>;

/// [`index_triple`] of a vector literal's components.
fn triple_of(c: [f64; 3]) -> [u32; 3] {
    index_triple(DVec3::from(c))
}

/// A normal POV-Ray accepts in a mesh: an all-zero one becomes x.
fn mesh_normal(n: DVec3) -> DVec3 {
    if n.x.abs() < 1e-10 && n.y.abs() < 1e-10 && n.z.abs() < 1e-10 {
        DVec3::X
    } else {
        n
    }
}

impl Parser {
    /// Reads keyword `k` or fails with POV-Ray's "Expected …" message.
    fn expect_keyword(&mut self, k: Keyword) -> PResult<()> {
        match self.accept_kw(k)? {
            Some(_) => Ok(()),
            None => {
                let t = self.next()?;
                self.expected(&format!("'{}'", k.as_str()), t)
            }
        }
    }

    /// Whether `t` starts a texture index after a face (a float), not the
    /// next face (a vector literal or vector identifier).
    fn starts_face_texture(&self, t: Tok) -> bool {
        match t.kind {
            TokenKind::Punct(Punct::Lt) | TokenKind::Vector { .. } => false,
            TokenKind::Ident(sym) => matches!(self.scopes.lookup(sym), Some(Value::Num(n)) if n.n == 1),
            _ => self.starts_expression(t),
        }
    }

    /// `triangle { p1, p2, p3 }` (keyword read).
    pub(super) fn parse_triangle(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("triangle")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "triangle");
        }
        let points = self.three_points()?;
        self.finish_object(Object::new(Shape::Triangle { points }, kw.span), kw, "triangle")
    }

    /// `smooth_triangle { p1, n1, p2, n2, p3, n3 }` (keyword read).
    pub(super) fn parse_smooth_triangle(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("smooth_triangle")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "smooth_triangle");
        }
        let mut points = [DVec3::ZERO; 3];
        let mut normals = [DVec3::ZERO; 3];
        for i in 0..3 {
            if i > 0 {
                self.opt_comma()?;
            }
            points[i] = self.parse_vector()?;
            self.opt_comma()?;
            let n = self.parse_vector()?;
            let len = n.length();
            normals[i] = if len == 0.0 { n } else { n * (1.0 / len) };
        }
        self.finish_object(
            Object::new(Shape::SmoothTriangle { points, normals }, kw.span),
            kw,
            "smooth_triangle",
        )
    }

    fn three_points(&mut self) -> PResult<[DVec3; 3]> {
        let mut points = [DVec3::ZERO; 3];
        for (i, p) in points.iter_mut().enumerate() {
            if i > 0 {
                self.opt_comma()?;
            }
            *p = self.parse_vector()?;
        }
        Ok(points)
    }

    /// `uv_vectors uv1, uv2, uv3` after a mesh triangle's points, if present.
    fn mesh_uvs(&mut self) -> PResult<[[f64; 2]; 3]> {
        let mut uvs = [[0.0; 2]; 3];
        if self.accept_kw(Keyword::UvVectors)?.is_some() {
            for (i, uv) in uvs.iter_mut().enumerate() {
                if i > 0 {
                    self.opt_comma()?;
                }
                let v = self.parse_vector()?;
                *uv = [v.x, v.y];
            }
        }
        Ok(uvs)
    }

    /// A texture identifier inside `texture { }` or `texture_list { }`.
    fn texture_ident(&mut self) -> PResult<Arc<Texture>> {
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::Texture(x)) = self.scopes.lookup(sym) {
                return Ok(Arc::new((**x).clone()));
            }
        }
        self.expected("'texture identifier'", t)
    }

    /// A mesh triangle's `texture { ID }` or `texture_list { A, B, C }`.
    fn mesh_triangle_textures(&mut self, lists: &mut Lists) -> PResult<([i32; 3], bool)> {
        if self.accept_kw(Keyword::Texture)?.is_some() {
            self.expect_open("texture")?;
            let t = self.texture_ident()?;
            self.expect(Punct::RBrace)?;
            let i = lists.texture(&t);
            return Ok(([i, -1, -1], false));
        }
        if self.accept_kw(Keyword::TextureList)?.is_some() {
            self.expect_open("texture_list")?;
            let mut ids = [-1; 3];
            for (i, id) in ids.iter_mut().enumerate() {
                if i > 0 {
                    self.opt_comma()?;
                }
                let t = self.texture_ident()?;
                *id = lists.texture(&t);
            }
            self.expect(Punct::RBrace)?;
            return Ok((ids, true));
        }
        Ok(([-1; 3], false))
    }

    /// `mesh { triangle { … } smooth_triangle { … } … [inside_vector v] }`.
    pub(super) fn parse_mesh(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("mesh")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "mesh");
        }
        let mut lists = Lists::default();
        let mut inside_vector = DVec3::ZERO;
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Triangle) => {
                    self.expect_open("triangle")?;
                    let pts = self.three_points()?;
                    let uvs = self.mesh_uvs()?;
                    let (tex, three) = self.mesh_triangle_textures(&mut lists)?;
                    self.expect(Punct::RBrace)?;
                    let Some(frame) = mesh_triangle_frame(pts[0], pts[1], pts[2], false) else {
                        continue;
                    };
                    let p = pts.map(|v| lists.vertex(v));
                    let uv = uvs.map(|v| lists.uv(v));
                    let normal = lists.normal(frame.normal);
                    let (tri, corners) = make_triangle(p, [0; 3], uv, normal, tex, three, false, &frame);
                    lists.data.push_triangle(tri, corners);
                }
                Some(Keyword::SmoothTriangle) => {
                    self.expect_open("smooth_triangle")?;
                    let mut pts = [DVec3::ZERO; 3];
                    let mut ns = [DVec3::ZERO; 3];
                    for i in 0..3 {
                        if i > 0 {
                            self.opt_comma()?;
                        }
                        pts[i] = self.parse_vector()?;
                        self.opt_comma()?;
                        ns[i] = mesh_normal(self.parse_vector()?);
                    }
                    let uvs = self.mesh_uvs()?;
                    let (tex, three) = self.mesh_triangle_textures(&mut lists)?;
                    self.expect(Punct::RBrace)?;
                    let ns = ns.map(|n| n * (1.0 / n.length()));
                    let l1 = (ns[0] - ns[1]).length_squared();
                    let l2 = (ns[0] - ns[2]).length_squared();
                    let smooth = l1 > 1e-10 || l2 > 1e-10;
                    let Some(frame) = mesh_triangle_frame(pts[0], pts[1], pts[2], smooth) else {
                        continue;
                    };
                    let p = pts.map(|v| lists.vertex(v));
                    let uv = uvs.map(|v| lists.uv(v));
                    let n = if smooth { ns.map(|v| lists.normal(v)) } else { [0; 3] };
                    let normal = lists.normal(frame.normal);
                    let (tri, corners) = make_triangle(p, n, uv, normal, tex, three, smooth, &frame);
                    lists.data.push_triangle(tri, corners);
                }
                Some(Keyword::InsideVector) => inside_vector = self.parse_vector()?,
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        if lists.data.triangles.is_empty() {
            return self.err(kw.span, "No triangles in triangle mesh.");
        }
        lists.data.inside_vector = solid_direction(inside_vector);
        let obj = Object::new(Shape::Mesh(Arc::new(lists.data)), kw.span);
        self.finish_object(obj, kw, "mesh")
    }

    /// `{ n, item, item, … }` of a mesh2 list. `item` reads item `i`;
    /// with `plain`, runs of plain vector literals are taken from the
    /// tokens directly (what `item` would read: they must end as `plain`
    /// says) and made into items by its function.
    fn mesh2_list<T>(
        &mut self,
        what: &str,
        plain: PlainItems<T>,
        mut item: impl FnMut(&mut Self, usize) -> PResult<T>,
    ) -> PResult<Vec<T>> {
        self.expect_open(what)?;
        let n = (self.parse_float()? as i64).max(0) as u64;
        let mut v = Vec::with_capacity(n.min(1 << 20) as usize);
        while (v.len() as u64) < n {
            if let Some((end, make)) = plain {
                let left = (n - v.len() as u64).min(usize::MAX as u64) as usize;
                self.plain_list_vectors(left, end, |c| v.push(make(c)));
                if v.len() as u64 == n {
                    break;
                }
            }
            self.opt_comma()?;
            let i = v.len();
            v.push(item(self, i)?);
        }
        self.opt_comma()?;
        self.expect(Punct::RBrace)?;
        Ok(v)
    }

    /// `mesh2 { vertex_vectors … face_indices … }`.
    pub(super) fn parse_mesh2(&mut self, kw: Tok) -> PResult<Object> {
        use Keyword::{
            FaceIndices, InsideVector, NormalIndices, NormalVectors, TextureList, UvIndices, UvVectors, VertexVectors,
        };
        self.expect_open("mesh2")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "mesh2");
        }
        let mut vertices: Option<Vec<DVec3>> = None;
        let mut normals: Vec<DVec3> = Vec::new();
        let mut uvs: Vec<[f64; 2]> = Vec::new();
        let mut textures: Vec<Arc<Texture>> = Vec::new();
        let vectors = Some((ItemEnd::CommaOrBrace, DVec3::from as fn([f64; 3]) -> DVec3));
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(VertexVectors) => {
                    vertices = Some(self.mesh2_list("vertex_vectors", vectors, |p, _| p.parse_vector())?)
                }
                Some(NormalVectors) => normals = self.mesh2_list("normal_vectors", vectors, |p, _| p.parse_vector())?,
                Some(UvVectors) => {
                    uvs = self.mesh2_list("uv_vectors", None, |p, _| {
                        let v = p.parse_vector()?;
                        Ok([v.x, v.y])
                    })?
                }
                Some(TextureList) => {
                    textures = self.mesh2_list("texture_list", None, |p, _| {
                        p.expect_keyword(Keyword::Texture)?;
                        p.expect_open("texture")?;
                        Ok(Arc::new(p.parse_texture_body()?))
                    })?;
                    break;
                }
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        let Some(vertices) = vertices else {
            return self.err(kw.span, "Vertex vectors not found in mesh2");
        };
        if vertices.is_empty() {
            return self.err(kw.span, "No vertices in triangle mesh.");
        }
        let ntex = textures.len() as i64;
        self.expect_keyword(FaceIndices)?;
        // Texture indices are kept only once a face has some.
        let mut face_textures: Vec<([i32; 3], usize)> = Vec::new();
        let faces = self.mesh2_list("face_indices", Some((ItemEnd::NextItemOrBrace, triple_of)), |p, i| {
            let v = p.parse_vector()?;
            let mut tex = [-1i32; 3];
            let mut count = 0;
            // Mostly the next face or the list's end follows.
            let plain = match p.raw_ahead(0) {
                Some(TokenKind::Punct(Punct::RBrace)) => true,
                Some(TokenKind::Punct(Punct::Comma)) => {
                    matches!(
                        p.raw_ahead(1),
                        Some(TokenKind::Vector { .. } | TokenKind::Punct(Punct::RBrace))
                    )
                }
                _ => false,
            };
            let next = if plain { None } else { Some(p.peek()?) };
            if let Some(next) = next.filter(|t| t.is(Punct::Comma)) {
                // Optional texture indices after the vertex triple.
                p.next()?;
                let t = p.peek()?;
                if p.starts_face_texture(t) {
                    tex[0] = p.parse_float()? as i32;
                    count = 1;
                    p.opt_comma()?;
                    let t = p.peek()?;
                    if p.starts_face_texture(t) {
                        tex[1] = p.parse_float()? as i32;
                        p.opt_comma()?;
                        tex[2] = p.parse_float()? as i32;
                        count = 3;
                    }
                } else {
                    p.unget(next);
                }
            }
            if count > 0 {
                face_textures.resize(i, ([-1; 3], 0));
                face_textures.push((tex, count));
            }
            Ok(index_triple(v))
        })?;
        if faces.is_empty() {
            return self.err(kw.span, "No triangles in triangle mesh.");
        }
        let mut uv_indices: Option<Vec<[u32; 3]>> = None;
        let mut normal_indices: Option<Vec<[u32; 3]>> = None;
        let triple = |p: &mut Self, _| Ok(index_triple(p.parse_vector()?));
        let triples = Some((ItemEnd::CommaOrBrace, triple_of as fn([f64; 3]) -> [u32; 3]));
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(UvIndices) if uv_indices.is_none() => {
                    uv_indices = Some(self.mesh2_list("uv_indices", triples, triple)?)
                }
                Some(NormalIndices) if normal_indices.is_none() => {
                    normal_indices = Some(self.mesh2_list("normal_indices", triples, triple)?)
                }
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        let mut inside_vector = DVec3::ZERO;
        if self.accept_kw(InsideVector)?.is_some() {
            inside_vector = self.parse_vector()?;
        }
        let nv = vertices.len() as u32;
        let nn = normals.len() as u32;
        if uvs.is_empty() {
            uvs.push([0.0, 0.0]);
        }
        let nuv = uvs.len() as u32;
        // Without their own lists, uv and normal indices are the vertex
        // indices (or all 0 for the one default uv).
        let uv_from_faces = match &uv_indices {
            Some(u) if u.len() != faces.len() => {
                return self.err(kw.span, "Number of uv indices must equal number of faces.")
            }
            Some(_) => false,
            None if nuv == nv => true,
            None if nuv == 1 => false,
            None => return self.err(kw.span, "Missing uv_indicies section in mesh2."),
        };
        let normals_from_faces = match &normal_indices {
            Some(n) if n.len() > faces.len() => return self.err(kw.span, "Too many normal indices in mesh2."),
            Some(_) => false,
            None if nn == nv => true,
            None if nn > 0 => return self.err(kw.span, "Missing normal_indicies section in mesh2."),
            None => false,
        };
        let mut data = MeshData {
            vertices: vertices.iter().map(|v| v.as_vec3()).collect(),
            normals: normals
                .iter()
                .map(|&n| {
                    let n = mesh_normal(n);
                    (n * (1.0 / n.length())).as_vec3()
                })
                .collect(),
            uvs,
            textures,
            triangles: Vec::with_capacity(faces.len()),
            inside_vector: solid_direction(inside_vector),
            ..MeshData::default()
        };
        let face_texture = |i: usize| face_textures.get(i).copied().unwrap_or(([-1; 3], 0));
        let uv_of = |i: usize, f: [u32; 3]| match &uv_indices {
            Some(u) => u[i],
            None if uv_from_faces => f,
            None => [0; 3],
        };
        let normals_of = |i: usize, f: [u32; 3]| match &normal_indices {
            Some(n) => n.get(i).copied(),
            None if normals_from_faces => Some(f),
            None => None,
        };
        // The checks first, face by face: the first bad face is reported.
        for (i, &f) in faces.iter().enumerate() {
            let (tex, count) = face_texture(i);
            if f.iter().any(|&x| x >= nv) {
                return self.err(kw.span, "Mesh face index out of range.");
            }
            if tex[..count].iter().any(|&t| t < 0 || t as i64 >= ntex) {
                return self.err(kw.span, "Texture index out of range in mesh2.");
            }
            if uv_of(i, f).iter().any(|&x| x >= nuv) {
                return self.err(kw.span, "Mesh UV index out of range.");
            }
            if normals_of(i, f).is_some_and(|ni| ni.iter().any(|&x| x >= nn)) {
                return self.err(kw.span, "Mesh normal index out of range.");
            }
        }
        // Then the precomputation, on all threads, a chunk at a time so
        // that little is held beside the mesh, one chunk appended while the
        // next is computed (from the points and listed normals, set aside
        // meanwhile). Face `i` gets normal slot `nn + i`: the listed
        // normals, then one per face.
        let vertices = std::mem::take(&mut data.vertices);
        let listed_normals = data.normals.clone();
        let face = |i: usize| {
            let f = faces[i];
            let (tex, count) = face_texture(i);
            let uv = uv_of(i, f);
            let pts = f.map(|x| vertices[x as usize].as_dvec3());
            let (smooth, n) = match normals_of(i, f) {
                Some(ni) => {
                    let ns = ni.map(|x| listed_normals[x as usize].as_dvec3());
                    let l1 = (ns[0] - ns[1]).length_squared();
                    let l2 = (ns[0] - ns[2]).length_squared();
                    (l1 > 1e-10 || l2 > 1e-10, ni)
                }
                None => (false, [0; 3]),
            };
            let normal_slot = nn + i as u32;
            let three = count == 3;
            match mesh_triangle_frame(pts[0], pts[1], pts[2], smooth) {
                Some(frame) => {
                    let (tri, corners) = make_triangle(f, n, uv, normal_slot, tex, three, smooth, &frame);
                    (frame.normal.as_vec3(), tri, corners)
                }
                // Degenerate faces stay, with a zero normal no ray can hit.
                None => {
                    let tri = MeshTriangle {
                        p: f,
                        normal: normal_slot,
                        smooth: false,
                        three_textures: three,
                        dominant_axis: 2,
                        v_axis: 2,
                        distance: 0.0,
                    };
                    let corners = TriangleCorners {
                        n,
                        perp: Vec3::ZERO,
                        uv,
                        textures: tex,
                    };
                    (Vec3::ZERO, tri, corners)
                }
            }
        };
        // A mesh without uv, normal or texture indices of its own has only
        // default per-corner data (and no listed normals): its faces are
        // precomputed in one go, straight into the lists the mesh keeps.
        let plain_faces = uv_indices.is_none()
            && !uv_from_faces
            && normal_indices.is_none()
            && !normals_from_faces
            && face_textures.is_empty();
        if plain_faces {
            (0..faces.len())
                .into_par_iter()
                .with_min_len(1024)
                .map(|i| {
                    let (normal, tri, _) = face(i);
                    (normal, tri)
                })
                .unzip_into_vecs(&mut data.normals, &mut data.triangles);
        } else {
            const CHUNK: usize = 1 << 13;
            let compute = |start: usize, out: &mut Vec<_>| {
                (start..(start + CHUNK).min(faces.len()))
                    .into_par_iter()
                    .with_min_len(1024)
                    .map(face)
                    .collect_into_vec(out)
            };
            let mut ready = Vec::with_capacity(CHUNK.min(faces.len()));
            let mut next = Vec::with_capacity(CHUNK.min(faces.len()));
            compute(0, &mut ready);
            data.normals.reserve(faces.len());
            for start in (CHUNK..faces.len() + CHUNK).step_by(CHUNK) {
                rayon::join(
                    || {
                        if start < faces.len() {
                            compute(start, &mut next)
                        }
                    },
                    || {
                        for (normal, tri, corners) in ready.drain(..) {
                            data.normals.push(normal);
                            data.push_triangle(tri, corners);
                        }
                    },
                );
                std::mem::swap(&mut ready, &mut next);
            }
        }
        data.vertices = vertices;
        let obj = Object::new(Shape::Mesh(Arc::new(data)), kw.span);
        self.finish_object(obj, kw, "mesh2")
    }

    /// `polygon { n, v1, v2, … }` (keyword read): loops closed by repeating
    /// their first point; the points are stored in the polygon's plane.
    pub(super) fn parse_polygon(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("polygon")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "polygon");
        }
        let n = self.parse_float()? as i64;
        if n < 3 {
            return self.err(kw.span, "Polygon needs at least three points.");
        }
        let mut pts = Vec::with_capacity((n as usize).min(1 << 16) + 1);
        for _ in 0..n {
            self.opt_comma()?;
            pts.push(self.parse_vector()?);
        }
        // Close loops: a point equal to the loop's start ends it.
        let mut start = 0;
        let mut closed = false;
        let mut i = 1;
        while i < pts.len() {
            closed = false;
            let d = pts[i] - pts[start];
            if d.x.abs() < 1e-10 && d.y.abs() < 1e-10 && d.z.abs() < 1e-10 {
                pts[i] = pts[start];
                i += 1;
                start = i;
                closed = true;
            }
            i += 1;
        }
        if !closed {
            self.warn(kw.span, "Polygon not closed. Closing it.");
            let s = pts[start.min(pts.len() - 1)];
            pts.push(s);
        }
        let obj = match polygon_frame(&pts) {
            Some((frame, points)) => {
                let mut o = Object::new(Shape::Polygon { points }, kw.span);
                o.transform = Some(Box::new(frame));
                o
            }
            // Degenerate or not planar: kept, never hit.
            None => Object::new(Shape::Polygon { points: Vec::new() }, kw.span),
        };
        self.finish_object(obj, kw, "polygon")
    }
}

/// A mesh's inside vector, if it makes the mesh solid.
fn solid_direction(v: DVec3) -> Option<DVec3> {
    if v.x.abs() < 1e-10 && v.y.abs() < 1e-10 && v.z.abs() < 1e-10 {
        None
    } else {
        Some(v * (1.0 / v.length()))
    }
}

/// The plane frame of a polygon's points (local → world) and the 2-D
/// points in it; None when degenerate or not planar.
fn polygon_frame(pts: &[DVec3]) -> Option<(Transform, Vec<[f64; 2]>)> {
    let o = pts[0];
    let mut it = pts.iter().skip(1);
    let u0 = it.by_ref().map(|p| *p - o).find(|u| u.length_squared() > 1e-10)?;
    let (v0, w) = it
        .map(|p| *p - o)
        .map(|v| (v, u0.cross(v)))
        .find(|(v, w)| v.length_squared() > 1e-10 && w.length_squared() > 1e-10)?;
    let u = v0.cross(w);
    let v = w.cross(u);
    let n = |a: DVec3| a * (1.0 / a.length());
    let (u, v, w) = (n(u), n(v), n(w));
    let mut out = Vec::with_capacity(pts.len());
    for p in pts {
        let d = *p - o;
        let z = d.x * w.x + d.y * w.y + d.z * w.z;
        if z.abs() > 1e-10 {
            return None;
        }
        out.push([d.x * u.x + d.y * u.y + d.z * u.z, d.x * v.x + d.y * v.y + d.z * v.z]);
    }
    Some((Transform::from_frame(o, u, v, w), out))
}
