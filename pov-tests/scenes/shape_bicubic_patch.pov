// bicubic_patch: keyword and positional headers, full grids and adaptive flatness (with T-junction cracks), degenerate corners, transformations moving the control points.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.3, 0> angle 50 }
light_source { <-4, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.4 }
plane { y, -0.5 pigment { checker rgb 0.8 rgb 0.4 } }
#declare P = bicubic_patch { type 1 u_steps 3 v_steps 3
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 2, 1>, <2, 0.5, 1>, <3, 1, 1>,
  <0, -0.5, 2>, <1, 0, 2>, <2, 1.5, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0, 3>, <3, 0.5, 3> }
object { P translate <-4.5, 0, -1.5> pigment { rgb <0.9, 0.5, 0.2> } }
bicubic_patch { type 0 flatness 0.05 u_steps 4 v_steps 2
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 2, 1>, <2, 0.5, 1>, <3, 1, 1>,
  <0, -0.5, 2>, <1, 0, 2>, <2, 1.5, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0, 3>, <3, 0.5, 3>
  rotate 30*y translate <-1, 0, -1> pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.6 } }
// Positional header (flatness 0.1) and a collapsed row: the pole's normal falls back to x.
bicubic_patch { 1 3 3
  <0, 1.5, 0> <0, 1.5, 0> <0, 1.5, 0> <0, 1.5, 0>
  <-1, 1, -1> <-0.5, 1, 1> <0.5, 1, 1> <1, 1, -1>
  <-1.5, 0, -1.5> <-0.7, 0, 1.5> <0.7, 0, 1.5> <1.5, 0, -1.5>
  <-1.5, -0.5, -1.5> <-0.7, -0.5, 1.5> <0.7, -0.5, 1.5> <1.5, -0.5, -1.5>
  scale 0.9 translate <3, 0, 0> pigment { rgb <0.4, 0.9, 0.4> } }
