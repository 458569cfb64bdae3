// matrix: a shear, with the matrix rows read in POV-Ray order.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> pigment { rgb <0.3, 0.8, 0.5> }
  matrix < 1, 0, 0,  0.6, 1, 0,  0, 0, 1,  0, 0, 0 > }
