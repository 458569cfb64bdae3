// cylindrical and planar patterns.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { cylindrical pigment_map { [0 planar color_map { [0 rgb <1, 0.25, 0.1>] [0.5 rgb <0.2, 0.9, 0.3>] [1 rgb <0.1, 0.2, 1>] } scale 0.3] [1 rgb <1, 1, 0.5>] } scale 1.2 } finish { ambient 0.25 } }
sphere { <0, 0.9, 0.5>, 0.9 pigment { cylindrical pigment_map { [0 planar color_map { [0 rgb <1, 0.25, 0.1>] [0.5 rgb <0.2, 0.9, 0.3>] [1 rgb <0.1, 0.2, 1>] } scale 0.3] [1 rgb <1, 1, 0.5>] } scale 1.2 } finish { ambient 0.25 phong 0.4 } }
