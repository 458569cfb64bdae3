//! Micro-benchmarks of the hot paths (divan): ray-shape intersection for
//! every shape family, BVH build and traversal, shading, and the lexer.
//! `cargo bench -p rovray-render --bench kernels`; figures in
//! docs/performance.md. Each intersection sample shoots a 32×32 grid of
//! rays at one object, so times are per 1024 rays.

use glam::DVec3;
use rovray_render::probe::Probe;
use rovray_scene::Scene;

fn main() {
    divan::main();
}

/// A scene from SDL text, with the system include folder for fonts and
/// the renderer's services for function height fields.
fn scene_of(sdl: &str) -> Scene {
    let options = rovray_sdl::ParseOptions {
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        services: Some(rovray_sdl::Services(std::rc::Rc::new(rovray_render::Services::new()))),
        ..Default::default()
    };
    let out = rovray_sdl::parse_text(sdl, "bench.pov", options);
    if let Some(d) = out.unsupported.first() {
        panic!("{}", d.render(&out.sources));
    }
    match out.result {
        Ok(s) => s,
        Err(d) => panic!("{}", d.render(&out.sources)),
    }
}

/// One object of each family, filling about the same area of the grid.
const SHAPES: &[(&str, &str)] = &[
    ("sphere", "sphere { 0, 1.5 }"),
    ("box", "box { -1.2, 1.2 rotate <20, 30, 0> }"),
    ("plane", "plane { <0.3, 0.2, -1>, 0.5 clipped_by { sphere { 0, 1.8 } } }"),
    ("cylinder", "cylinder { -1.5*y, 1.5*y, 1 rotate 30*x }"),
    ("cone", "cone { -1.5*y, 1.2, 1.5*y, 0.2 rotate 30*x }"),
    ("disc", "disc { 0, <0, 0.3, -1>, 1.5 }"),
    ("torus", "torus { 1.1, 0.4 rotate -70*x }"),
    ("torus_sturm", "torus { 1.1, 0.4 sturm rotate -70*x }"),
    ("ovus", "ovus { 1, 0.6 translate -0.5*y }"),
    ("quadric", "quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -2 }"),
    ("quartic", "quartic { <1,0,0,0,1,0,0,0,0,-1.5,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,-1.5,0,0,0> }"),
    ("superellipsoid", "superellipsoid { <0.3, 0.6> scale 1.3 }"),
    ("cubic", "cubic { <1,0,0,0,0,0,0,0,0,0, 1,0,0,0,0,0, 1,0,0,-1> clipped_by { box { -1.8, 1.8 } } }"),
    ("smooth_triangle", "smooth_triangle { <-1.5, -1.5, 0>, <0, 0, -1>, <1.5, -1.5, 0>, <0.5, 0, -1>, <0, 1.5, 0.5>, <0, 0.5, -1> }"),
    ("polygon", "polygon { 6, <-1.5, -1.5>, <1.5, -1.5>, <1.5, 1.5>, <0, 0.5>, <-1.5, 1.5>, <-1.5, -1.5> }"),
    ("bicubic_patch", "bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4 <-1.5,-1.5,0>, <-0.5,-1.5,1>, <0.5,-1.5,-1>, <1.5,-1.5,0>, <-1.5,-0.5,1>, <-0.5,-0.5,0>, <0.5,-0.5,0>, <1.5,-0.5,1>, <-1.5,0.5,-1>, <-0.5,0.5,0>, <0.5,0.5,0>, <1.5,0.5,-1>, <-1.5,1.5,0>, <-0.5,1.5,1>, <0.5,1.5,-1>, <1.5,1.5,0> }"),
    ("triangle", "triangle { <-1.5, -1.5, 0>, <1.5, -1.5, 0>, <0, 1.5, 0.5> }"),
    ("lathe", "lathe { cubic_spline 6, <0,-1.5>, <0.5,-1.5>, <1.2,-0.5>, <0.6,0.5>, <1,1.5>, <0,1.5> }"),
    ("sor", "sor { 5, <0,-1.5>, <1,-1.2>, <0.5,0>, <1.1,1.2>, <0,1.5> }"),
    ("prism", "prism { linear_spline -1, 1, 6, <-1,-1>, <1,-1>, <1.3,0.5>, <0,1.4>, <-1.3,0.5>, <-1,-1> rotate -90*x }"),
    ("prism_cubic", "prism { cubic_spline -1, 1, 8, <-1,-1.2>, <0,-1>, <1,0>, <0,1.3>, <-1,0>, <0,-1>, <1,0>, <0,1.3> rotate -90*x }"),
    ("blob", "blob { threshold 0.6 sphere { <-0.6, 0, 0>, 1, 1 } sphere { <0.6, 0, 0>, 1, 1 } cylinder { -y, y, 0.5, 1 } }"),
    ("isosurface", "isosurface { function { x*x + y*y + z*z - 2 + 0.3*sin(4*x) } contained_by { box { -2, 2 } } max_gradient 6 }"),
    ("julia_fractal", "julia_fractal { <-0.08, 0.7, 0.2, 0> quaternion sqr max_iteration 8 precision 20 scale 1.2 }"),
    ("text", "text { ttf \"timrom.ttf\" \"Ag\" 0.5, 0 scale 3 translate <-2, -0.8, 0> }"),
    ("height_field", "height_field { function 64, 64 { 0.5 + 0.3*sin(8*x)*cos(6*y) } translate -0.5 scale 3 rotate -60*x }"),
    ("sphere_sweep_linear", "sphere_sweep { linear_spline 3, <-1.5, -1, 0>, 0.4, <0, 1, 0>, 0.6, <1.5, -1, 0>, 0.3 }"),
    ("sphere_sweep_cubic", "sphere_sweep { cubic_spline 5, <-2, 0, 0>, 0.4, <-1, -1, 0>, 0.5, <0, 1, 0>, 0.6, <1, -1, 0>, 0.5, <2, 0, 0>, 0.4 }"),
    ("parametric", "parametric { function { 1.5 * cos(u) * (1 + 0.3 * cos(v)) } function { 1.5 * sin(u) * (1 + 0.3 * cos(v)) } function { 0.45 * sin(v) } <0, 0>, <2 * pi, 2 * pi> contained_by { box { -2, 2 } } max_gradient 2 accuracy 0.01 }"),
    ("mesh_1k", ""),
];

/// A mesh of 32×16 quads (1024 triangles) on a wavy sheet.
fn mesh_sdl() -> String {
    let mut s = String::from("mesh {\n");
    let p = |i: i32, j: i32| {
        let (x, y) = (i as f64 / 32.0 * 3.0 - 1.5, j as f64 / 16.0 * 3.0 - 1.5);
        format!("<{x}, {y}, {}>", 0.2 * (3.0 * x).sin() * (2.0 * y).cos())
    };
    for i in 0..32 {
        for j in 0..16 {
            s += &format!("triangle {{ {}, {}, {} }}\n", p(i, j), p(i + 1, j), p(i + 1, j + 1));
            s += &format!("triangle {{ {}, {}, {} }}\n", p(i, j), p(i + 1, j + 1), p(i, j + 1));
        }
    }
    s + "}"
}

/// The 32×32 grid of rays towards +z over [-2, 2]².
fn grid() -> Vec<(DVec3, DVec3)> {
    (0..32)
        .flat_map(|j| (0..32).map(move |i| (i, j)))
        .map(|(i, j)| {
            let o = DVec3::new(i as f64 / 31.0 * 4.0 - 2.0, j as f64 / 31.0 * 4.0 - 2.0, -10.0);
            (o, DVec3::Z)
        })
        .collect()
}

#[divan::bench(args = SHAPES.iter().map(|s| s.0))]
fn intersect(bencher: divan::Bencher, name: &str) {
    let sdl = match SHAPES.iter().find(|s| s.0 == name) {
        Some((_, "")) => mesh_sdl(),
        Some((_, s)) => s.to_string(),
        None => unreachable!("listed shape"),
    };
    let mut probe = Probe::new(&scene_of(&sdl));
    let rays = grid();
    let hits = rays.iter().filter(|(o, d)| probe.first_hit(*o, *d).is_some()).count();
    assert!(hits > 100, "{name}: {hits} of {} rays hit", rays.len());
    bencher.bench_local(|| rays.iter().filter(|(o, d)| probe.first_hit(*o, *d).is_some()).count());
}

/// `n` spheres in a cube, as the generated benchmark scenes place them.
fn spheres(n: usize) -> Scene {
    let side = (n as f64).cbrt().ceil() as usize;
    let mut s = String::new();
    for k in 0..n {
        let (i, j, l) = (k % side, k / side % side, k / side / side);
        let c = |v: usize| v as f64 / side as f64 * 4.0 - 2.0;
        s += &format!("sphere {{ <{}, {}, {}>, {} }}\n", c(i), c(j), c(l), 1.5 / side as f64);
    }
    scene_of(&s)
}

#[divan::bench(args = [1_000, 100_000])]
fn bvh_build(bencher: divan::Bencher, n: usize) {
    let scene = spheres(n);
    bencher.bench_local(|| Probe::new(&scene));
}

#[divan::bench(args = [100, 10_000, 100_000])]
fn bvh_traverse(bencher: divan::Bencher, n: usize) {
    let mut probe = Probe::new(&spheres(n));
    let rays = grid();
    bencher.bench_local(|| rays.iter().filter(|(o, d)| probe.first_hit(*o, *d).is_some()).count());
}

#[divan::bench]
fn shade_textured_glass_and_mirror(bencher: divan::Bencher) {
    let scene = scene_of(
        "#version 3.7; global_settings { assumed_gamma 1 }
         camera { location -10*z look_at 0 }
         light_source { <5, 8, -6> 1 }
         plane { y, -1.5 pigment { checker rgb 1 rgb 0.2 } finish { reflection 0.2 } }
         sphere { <-0.8, 0, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }
         sphere { <1, 0.3, 1>, 1 pigment { granite scale 0.5 } normal { bumps 0.4 scale 0.2 } finish { phong 1 } }",
    );
    let probe = Probe::new(&scene);
    let rays = grid();
    bencher.bench_local(|| probe.shade(&rays));
}

#[divan::bench]
fn lex_mesh_text(bencher: divan::Bencher) {
    let text = mesh_sdl().repeat(8);
    bencher
        .counter(divan::counter::BytesCount::new(text.len()))
        .bench_local(|| rovray_sdl::lexer::lex(&text, &mut rovray_sdl::intern::Interner::default()).is_ok());
}
