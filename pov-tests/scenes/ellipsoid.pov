// A non-uniformly scaled, rotated sphere (ellipsoid) with a pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { 0, 1 pigment { checker rgb 1 rgb <1, 0.3, 0.2> scale 0.3 } scale <1.4, 0.6, 0.8> rotate <0, 30, 20> translate <0, 0.9, 0> finish { phong 0.7 } }
