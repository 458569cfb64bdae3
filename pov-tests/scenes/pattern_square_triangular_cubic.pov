// square, triangular and cubic: default colours, colour lists, and lists of normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 4, -5> look_at <0, 0, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { square scale 0.5 } translate -x*2 }
plane { y, -0.01 pigment { triangular rgb <1,0.5,0>, rgb <0.2,0.4,1>, rgb 1, rgb <0.5,1,0.5>, rgb <1,0,1>, rgb 0.3 scale 0.7 } clipped_by { box { <-0.5,-1,-10>, <10,1,10> } } }
sphere { <-1, 1, 0>, 1 pigment { cubic } }
sphere { <1.4, 1, -0.5>, 0.8 pigment { cubic rgb 1, rgb <1,0,0>, rgb <0,1,0>, rgb <0,0,1>, rgb <1,1,0>, rgb 0 } rotate <20,30,0> }
box { <-3,0,-3>, <-2,0.8,-2> pigment { rgb 1 } normal { square normal { bumps 1 scale 0.05 }, normal { dents 1 scale 0.1}, normal {gradient x}, normal {quilted} scale 0.3 } }
box { <2,0,-3>, <3,0.8,-2> pigment { triangular scale 0.2 } }
box { <-0.6,0,-3.5>, <0.6,0.5,-2.5> pigment { rgb 1 } normal { cubic 0.8 } }
