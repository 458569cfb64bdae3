// ovus: a pointed egg (bottom larger), a top-heavy one, one rotated, one in
// CSG (inside test), and a top radius of twice the bottom (a sphere).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
ovus { 1, 0.5 translate <-2.6, 1, 0> pigment { rgb <1, 0.4, 0.2> } finish { phong 0.8 } }
ovus { 0.6, 0.9 translate <-0.8, 0.6, 0.5> pigment { rgb <0.2, 0.7, 1> } }
ovus { 0.8, 0.8 sturm rotate -60*z translate <1.2, 0.9, 0> pigment { rgb <0.4, 1, 0.3> } }
difference { ovus { 0.7, 0.4 } box { <-1, 0.3, -1>, <0, 2, 0> } translate <2.9, 0.7, -1> pigment { rgb <1, 1, 0.3> } }
ovus { 0.3, 0.7 translate <0.2, 0.5, -2.5> pigment { rgb <1, 0.5, 1> } }
