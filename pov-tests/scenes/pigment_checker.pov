// checker with colours and with pigments, scaled and rotated with the object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { checker pigment { rgb <1, 0.9, 0.7> } pigment { rgb <0.5, 0.2, 0.1> } } rotate 30*y }
box { <-1, 0, -1>, <1, 1.2, 1> pigment { checker rgb <0.2,0.4,1> rgb 1 scale 0.5 } rotate 20*y }
