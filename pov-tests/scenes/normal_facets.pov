// facets: on the normal (default, size, metric 1 and 3, scaled) and on the point (coords), against POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.8, 0> }
light_source { <3, 8, -5> rgb 1 }
light_source { <-5, 3, -2.7> rgb <0.4,0.4,0.6> }
plane { y, 0 pigment { rgb 0.7 } normal { facets coords 0.5 size 0.3 } }
sphere { <-1.6, 1, 0>, 1 pigment { rgb <1,0.6,0.3> } normal { facets } finish { phong 0.8 } }
sphere { <0.6, 1, 0.5>, 1 pigment { rgb <0.3,0.6,1> } normal { facets size 0.25 metric 1 } finish { specular 0.6 } }
sphere { <2.2, 0.8, -0.6>, 0.7 pigment { rgb <0.4,1,0.4> } normal { facets size 0.2 metric <3, 0, 0> scale 0.5 } }
box { <-0.4, 0, -2>, <0.6, 0.6, -1> pigment { rgb 1 } normal { facets coords 1 size 0.1 rotate 30*y } }
