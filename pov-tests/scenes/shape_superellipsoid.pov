// superellipsoid: rounded box, star, pinched; transformed and in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
superellipsoid { <0.2, 0.2> scale 0.7 translate <-2.4, 0.7, 0> pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
superellipsoid { <2.5, 2.5> scale 0.8 translate <-0.8, 0.8, 0> pigment { rgb <0.3, 0.6, 1> } }
superellipsoid { <1, 0.3> scale <0.7, 0.5, 0.7> rotate 30*y translate <0.8, 0.5, 0> pigment { rgb <0.4, 1, 0.4> } }
difference { superellipsoid { <0.4, 0.8> scale 0.7 } sphere { <0, 0.5, -0.5>, 0.5 } translate <2.4, 0.7, 0> pigment { rgb <1, 1, 0.3> } }
