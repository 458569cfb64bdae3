// uv_mapping on lathes (v along the spline, segment by segment), surfaces
// of revolution (v by height per segment, caps below 0 and above 1),
// bicubic patches (the patch parameters onto uv_vectors) and parametric
// surfaces (their own u and v).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-10, 20, -15> rgb 1 }
lathe { cubic_spline 6, <0.2,-1>, <0.4,-1>, <0.8,-0.3>, <0.4,0.4>, <0.6,1>, <0.5,1.2>
  pigment { uv_mapping checker rgb <1,0.25,0.1> rgb 1 scale <0.0625, 0.1, 1> } rotate -20*x translate <-2.4, 0, 0> }
sor { 6, <0,-0.5>, <0.6,-1>, <0.8,-0.3>, <0.4,0.4>, <0.6,1>, <0.5,1.2>
  pigment { uv_mapping checker rgb <0,0.3,1> rgb 1 scale <0.0625, 0.0833333, 1> }
  rotate -30*x translate <-0.8, 0, 0> }
bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4
  uv_vectors <0,0>, <2,0>, <2,1>, <0,1>
  <0,0,0>, <1,0,0.5>, <2,0,-0.5>, <3,0,0>,
  <0,1,0.5>, <1,1,1>, <2,1,0>, <3,1,0.5>,
  <0,2,-0.5>, <1,2,0>, <2,2,1>, <3,2,0>,
  <0,3,0>, <1,3,0.5>, <2,3,0>, <3,3,0.3>
  pigment { uv_mapping checker rgb <0.1,0.6,0.2> rgb 1 scale 0.125 }
  scale 0.6 rotate <-30, 20, 0> translate <0.4, -0.8, 0> }
parametric {
  function { u }
  function { 0.15 * sin(3 * u) * cos(2 * v) }
  function { v }
  <-0.7, -0.7>, <0.7, 0.7>
  contained_by { box { <-0.7, -0.2, -0.7>, <0.7, 0.2, 0.7> } }
  max_gradient 1.5
  accuracy 0.006
  precompute 10, x, y, z
  pigment { uv_mapping checker rgb <0.7,0.1,0.6> rgb 1 scale 0.2 }
  rotate <-50, 20, 0> translate <2.5, 0.4, 0> }
plane { y, -1.2 pigment { rgb 0.6 } }
