// uv_mapping inside a normal: the pattern perturbs the normal at the
// surface's <u, v, 0> (a sphere, a box and a torus; one normal with a
// normal_map inside).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> angle 50 }
light_source { <-10, 20, -15> rgb 1 }
sphere { 0, 1 pigment { rgb <1,0.6,0.3> } normal { uv_mapping bumps 0.8 scale <0.05, 0.1, 1> } finish { phong 0.8 } translate <-2.2, 0.2, 0> }
box { -0.8, 0.8 pigment { rgb <0.4,0.7,1> } normal { uv_mapping gradient x 1 scale 0.05 } finish { specular 0.6 } rotate <20, 30, 0> translate <0, 0.2, 0> }
torus { 0.7, 0.3 pigment { rgb <0.5,1,0.5> } normal { uv_mapping checker normal { wrinkles 1 scale 0.1 } normal { dents 2 scale 0.05 } scale 0.125 } finish { phong 0.5 } rotate -60*x translate <2.2, 0.2, 0> }
plane { y, -1 pigment { rgb 0.5 } }
