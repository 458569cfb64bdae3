// bounded_by: kept on a quartic and on CSG (rays must hit the bound), removed on a sphere whose box still crops it (3+ objects).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
torus { 0.8, 0.3 bounded_by { box { <-1.2, -0.4, -1.2>, <0.2, 0.4, 1.2> } } rotate -60*x translate <-2.2, 1.1, 0> pigment { rgb <1, 0.5, 0.2> } }
quartic { <1, 0, 0, 0, 1, 0, 0, 1, 0, -5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, -5, 0, 0, 0, 0, 1, 0, -5, 0, 11.8>
  bounded_by { sphere { 0, 2.5 } } scale 0.3 translate <0, 1, 0> pigment { rgb <0.3, 0.6, 1> } }
// (no_shadow: POV-Ray shadows of a cropped object depend on its pixel order, through its shadow cache)
sphere { 0, 0.9 bounded_by { box { -0.5, 0.5 } } translate <2.2, 1, 0> pigment { rgb <1, 1, 0.3> } no_shadow }
union { sphere { <-0.4, 0, 0>, 0.5 } sphere { <0.4, 0, 0>, 0.5 } bounded_by { box { <-1, -0.2, -1>, <1, 0.2, 1> } }
  translate <0, 0.6, -2> pigment { rgb <0.5, 1, 0.5> } }
