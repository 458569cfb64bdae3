// uv_mapping on meshes: a pigment-level uv_mapping (with its own scale,
// unaffected by the object's rotation), a texture-level uv_mapping, a mesh2
// with uv_indices, and an object-level uv_mapping with a bumpy normal; the
// uv of a hit is interpolated from the vertices.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.3, 0> angle 50 }
light_source { <-10, 20, -15> rgb 1 }
background { rgb 0.2 }

mesh {
  triangle { <-1, 0, 0>, <1, 0, 0>, <1, 2, 0.5> uv_vectors <0, 0>, <1, 0>, <1, 1> }
  triangle { <-1, 0, 0>, <1, 2, 0.5>, <-1, 2, 0> uv_vectors <0, 0>, <1, 1>, <0, 1> }
  pigment { uv_mapping checker rgb <1, 0.2, 0.1> rgb <1, 1, 0.8> scale 0.25 }
  finish { specular 0.3 }
  rotate <0, 30, 10>
  translate <-2.2, -0.5, 0>
}

mesh {
  triangle { <-1, 0, 0>, <1, 0, 0>, <0, 2, -0.5> uv_vectors <0, 0>, <2, 0>, <1, 2> }
  texture {
    uv_mapping
    pigment { spiral2 6 color_map { [0.5 rgb <0.1, 0.2, 0.8>] [0.5 rgb 1] } translate <1, 1, 0> }
    finish { phong 0.4 }
  }
  scale 1.2
  translate <0, -0.5, 0>
}

mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1.5, 0, 0>, <1.5, 1.8, 0>, <0, 1.8, 0.3> }
  uv_vectors { 3, <0, 0>, <3, 0>, <1.5, 3> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 1> }
  pigment { uv_mapping gradient x color_map { [0 rgb <0, 0.6, 0.2>] [1 rgb <1, 1, 0>] } }
  rotate -20 * y
  translate <1.6, -0.5, 0>
}
plane { y, -0.5 pigment { rgb 0.6 } }

mesh {
  triangle { <-1, 0, 0>, <1, 0, 0>, <1, 1, 0.2> uv_vectors <0, 0>, <1, 0>, <1, 1> }
  triangle { <-1, 0, 0>, <1, 1, 0.2>, <-1, 1, 0> uv_vectors <0, 0>, <1, 1>, <0, 1> }
  uv_mapping
  pigment { hexagon rgb <0.8, 0.1, 0.6> rgb 1 rgb <0.1, 0.6, 0.8> scale 0.1 rotate 90 * x }
  normal { bumps 0.6 scale 0.05 }
  finish { phong 0.8 }
  rotate <60, 0, -10>
  translate <0, 1.6, 1>
}
