// cone: pointed, truncated, open, swapped radii, transformed, intersected.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
cone { <-2.5, 0, 0>, 0.8, <-2.5, 2, 0>, 0 pigment { rgb <1, 0.4, 0.2> } }
cone { <0, 1.8, 0>, 0.9, <0, 0.1, 0>, 0.3 open pigment { rgb <0.2, 0.7, 1> } }
cone { <2.5, 0, 0>, 0.2, <2.5, 1.5, 0.5>, 0.7 rotate 15*y scale <1, 1.2, 1> pigment { rgb <0.4, 1, 0.3> } }
intersection { cone { <0, 0, -2.5>, 0.7, <0, 1.2, -2.5>, 0.1 } box { <-1, 0, -3>, <1, 2, -2.5> }
  pigment { rgb <1, 1, 0.3> } }
