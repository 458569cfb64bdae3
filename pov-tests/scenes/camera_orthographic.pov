// orthographic without up/right: the view is scaled to the look_at distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 3, -4> look_at <0, 0.5, 0> }
light_source { <-3, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
box { <-1,0,-1>, <1,1,1> pigment { rgb <1,0.4,0.2> } }
sphere { <1.5, 0.5, 1>, 0.5 pigment { rgb <0.3,1,0.3> } }
