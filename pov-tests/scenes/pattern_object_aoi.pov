// object pattern (identifier and inline objects, pigment, normal and texture lists, default colours) and aoi, against POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.5, 0> }
light_source { <3, 8, -5> rgb 1 }
#declare Star = prism { linear_sweep linear_spline -1, 1, 6, <0,1>, <0.3,0.2>, <1,0>, <0.3,-0.2>, <0,-1>, <0,1> }
plane { y, 0 pigment { object { Star rgb <1,0.8,0.2>, rgb <0.2,0.3,0.8> } scale 1.5 translate <0.5, 0, -2> } }
sphere { <-1.5, 1, 0>, 1 pigment { object { sphere { <-1.2, 1.3, -0.7>, 0.7 } } } }
sphere { <1.5, 1, 0>, 1 pigment { aoi color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [0.75 rgb <0,0,1>] [1 rgb 1] } } }
box { <-0.5, 0, -1.5>, <0.5, 1, -0.5> pigment { rgb 0.8 } normal { object { difference { box { -1, 1 } sphere { 0, 1.2 } } normal { bumps 1 scale 0.1 }, normal { granite 0.5 } } scale 0.4 translate <0, 0.5, -1> } }
torus { 0.6, 0.2 rotate x*90 translate <0, 1.8, 0.5> texture { object { box { <-1, -1, -1>, <0, 3, 1> } texture { pigment { rgb <1,0,0> } } texture { pigment { aoi } finish { phong 1 } } } } }
