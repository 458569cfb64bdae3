// mesh2: vertex and normal vectors, face and normal indices, a texture_list with per-face and three-texture faces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.6, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
mesh2 {
  vertex_vectors { 9, <-2, 0, -1>, <0, 0.5, -1.2>, <2, 0, -1>, <-2, 1, 0>, <0, 1.8, 0>, <2, 1, 0>, <-2, 0.2, 1>, <0, 0.8, 1.2>, <2, 0.2, 1> }
  normal_vectors { 9, <-0.3, 1, -0.3>, <0, 1, -0.6>, <0.3, 1, -0.3>, <-0.5, 1, 0>, <0, 1, 0>, <0.5, 1, 0>, <-0.3, 1, 0.3>, <0, 1, 0.6>, <0.3, 1, 0.3> }
  texture_list { 3, texture { pigment { rgb <1, 0.3, 0.2> } } texture { pigment { rgb <0.2, 0.9, 0.3> } } texture { pigment { rgb <0.3, 0.4, 1> } finish { phong 0.5 } } }
  face_indices { 8, <0, 1, 4>, 0, <0, 4, 3>, 1, <1, 2, 5>, 2, <1, 5, 4>, 0, 1, 2, <3, 4, 7>, 1, <3, 7, 6>, 2, <4, 5, 8>, 0, <4, 8, 7>, 2, 1, 0 }
  normal_indices { 8, <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4>, <3, 4, 7>, <3, 7, 6>, <4, 5, 8>, <4, 8, 7> }
  rotate -10*x translate 0.2*y
}
