// slope: simple and block forms, ranges (including the lo-only quirk), altitude, point_at, in a pigment (sees the layer's perturbed normal) and as a texture_map pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -10> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -10> rgb 1 }
#declare M = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb <0.9, 0.9, 0.3>] [1 rgb <0.8, 0.2, 0.1>] }
sphere { 0, 1.2 pigment { slope y color_map { M } } translate <-3, 1.4, 0> }
sphere { 0, 1.2 pigment { slope { x, 0.3, 0.8 } color_map { M } } translate <0, 1.4, 0> }
sphere { 0, 1.2 pigment { slope { y, 0.5 } color_map { M } } translate <3, 1.4, 0> }
sphere { 0, 1.2 pigment { slope { y*2 altitude y, -1, 1 } color_map { M } } normal { bumps 0.5 scale 0.2 } translate <-3, -1.4, 0> }
sphere { 0, 1.2 pigment { slope { point_at <0, 5, -5> } color_map { M } } translate <0, -1.4, 0> }
sphere { 0, 1.2
  texture { slope { -y, 0, 0.5 altitude y, 0.2, 1.2 }
    texture_map { [0.4 pigment { rgb <0.2, 0.6, 0.2> }] [0.6 pigment { rgb <0.6, 0.4, 0.3> }] [0.6 pigment { rgb 1 }] } }
  translate <3, -1.4, 0> }
