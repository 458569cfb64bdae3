//! mesh2 lists: items that are plain vector literals, which the parser
//! takes straight from the tokens, read as the same items written as
//! expressions, whatever stands around them (directives, macro calls,
//! missing commas, face texture indices).

use rovray_scene::{MeshData, Shape};
use rovray_sdl::{parse_text, ParseOptions};

fn mesh(src: &str) -> MeshData {
    let out = parse_text(src, "test.pov", ParseOptions::default());
    let scene = match out.result {
        Ok(scene) => scene,
        Err(d) => panic!("parse failed: {}", d.render(&out.sources)),
    };
    match &scene.objects[0].shape {
        Shape::Mesh(data) => (**data).clone(),
        _ => panic!("not a mesh"),
    }
}

/// The scene with every `<…>` item of `items` written as `<…>+0`, an
/// expression no fast path takes.
fn as_expressions(items: &str) -> String {
    items.replace('>', ">+0")
}

const MACROS: &str = "#version 3.7;\n#macro V(A) <A, 1, 2> #end\n#macro Two() <0, 0, 0>, <1, 0, 0> #end\n";

#[test]
fn plain_list_items_read_as_the_same_items_written_as_expressions() {
    let lists = [
        // A macro call, a trailing comma.
        "vertex_vectors { 7, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, V(3), <1, 1, 0>, <0, 0, 1>, <1, 0, 1>, }",
        // A list split by a directive, and ending inside a macro body.
        "normal_vectors { 5, <0, 1, 0> #if (1) , <1, 1, 0> #end , <0, 1, 1>, Two() }",
        "texture_list { 2, texture { pigment { rgb 1 } } texture { pigment { rgb 0.5 } } }",
        // Faces with one and three texture indices, one without a comma
        // before the next face, truncated indices.
        "face_indices { 6, <0, 1, 2>, <1, 4, 2>, 1, <0, 2, 5> <2, 4, 6>, 0, 1, 0, <3.7, 1, 4>, <1, 5, 6> }",
        "normal_indices { 6, <0, 1, 2>, <1, 2, 3>, <0, 1, 2>, <3, 2, 1> <0, 0, 1>, <1, 1, 1> }",
    ];
    let plain = format!("{MACROS}mesh2 {{ {} }}", lists.join("\n"));
    let expressions = format!(
        "{MACROS}mesh2 {{ {} }}",
        lists
            .map(|l| if l.starts_with("texture_list") {
                l.to_string()
            } else {
                as_expressions(l)
            })
            .join("\n")
    );
    assert_ne!(plain, expressions);
    let a = mesh(&plain);
    assert_eq!(a.vertices.len(), 7);
    assert_eq!(a.vertices[3], rovray_scene::glam::Vec3::new(3.0, 1.0, 2.0));
    assert_eq!(a.triangles.len(), 6);
    assert_eq!(a.texture_indices[1], [1, -1, -1]);
    // Three textures, in the corners' order (which the orientation swap may change).
    let mut three = a.texture_indices[3];
    three.sort();
    assert_eq!(three, [0, 0, 1]);
    assert_eq!(a, mesh(&expressions));
}

#[test]
fn a_face_count_short_of_the_faces_written_stops_the_list_where_povray_does() {
    let src = "#version 3.7;\nmesh2 { vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } face_indices { 1, <0, 1, 2>, <0, 2, 1> } }";
    let out = parse_text(src, "test.pov", ParseOptions::default());
    let Err(d) = out.result else {
        panic!("expected an error")
    };
    assert!(d.message.contains("'}'"), "{}", d.message);
}

/// A strip of `faces` faces over `faces + 2` vertices, with one uv per
/// vertex when `uvs` (so that every face has uv indices of its own).
fn strip(faces: usize, uvs: bool) -> String {
    let mut src = format!("#version 3.7;\nmesh2 {{ vertex_vectors {{ {}", faces + 2);
    for i in 0..faces + 2 {
        src += &format!(", <{}, {}, {}>", i / 2, i % 2, (i * 7 % 5) as f64 * 0.1);
    }
    src += " }";
    if uvs {
        src += &format!(" uv_vectors {{ {}", faces + 2);
        for i in 0..faces + 2 {
            src += &format!(", <{}, 0.5>", i % 3);
        }
        src += " }";
    }
    src += &format!(" face_indices {{ {faces}");
    for i in 0..faces {
        src += &format!(", <{}, {}, {}>", i, i + 1, i + 2);
    }
    src + " } }"
}

#[test]
fn faces_precomputed_in_chunks_keep_their_order_and_normals() {
    // 20,001 faces: without uvs the faces are precomputed in one go, with
    // them in several chunks, the last one short; both give the same.
    let faces = 20_001;
    let plain = mesh(&strip(faces, false));
    let with_uvs = mesh(&strip(faces, true));
    for m in [&plain, &with_uvs] {
        assert_eq!(m.triangles.len(), faces);
        assert_eq!(m.normals.len(), faces);
        for (i, t) in m.triangles.iter().enumerate() {
            let mut p = t.p;
            p.sort();
            assert_eq!(p, [i as u32, i as u32 + 1, i as u32 + 2], "face {i}");
            assert_eq!(t.normal, i as u32, "face {i}");
            // The face normal is the unit normal of this face's plane.
            let v = p.map(|k| m.vertices[k as usize]);
            let n = (v[2] - v[0]).cross(v[1] - v[0]).normalize();
            assert!(m.normals[i].dot(n).abs() > 0.999, "face {i}");
        }
    }
    assert_eq!(plain.triangles, with_uvs.triangles);
    assert_eq!(plain.normals, with_uvs.normals);
    // Per-corner lists only where some face needs them: the uv indices
    // follow the (possibly swapped) vertex indices; flat faces keep no
    // smooth-normal data.
    assert!(plain.uv_indices.is_empty() && plain.smooth_corners.is_empty());
    assert_eq!(with_uvs.uv_indices.len(), faces);
    assert!(with_uvs.smooth_corners.is_empty());
    for (t, uv) in with_uvs.triangles.iter().zip(&with_uvs.uv_indices) {
        assert_eq!(t.p, *uv);
    }
}
