// torus: plain, rotated, scaled, sturm, and used in CSG (inside test).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
torus { 0.8, 0.3 translate <-2.3, 0.3, 0> pigment { rgb <1, 0.4, 0.2> } }
torus { 0.7, 0.25 rotate 70*x translate <0, 1, 0.5> pigment { rgb <0.2, 0.7, 1> } finish { phong 0.8 } }
torus { 0.7, 0.2 sturm scale <1, 2, 1> rotate 30*z translate <2.3, 1, 0> pigment { rgb <0.4, 1, 0.3> } }
difference { torus { 0.6, 0.3 } box { <-1, 0, -1>, <0, 1, 0> } translate <0, 0.3, -2.3> pigment { rgb <1, 1, 0.3> } }
