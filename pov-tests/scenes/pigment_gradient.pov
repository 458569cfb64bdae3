// gradient with a color_map; transformations after the pigment move it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.8, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { gradient x color_map { [0 rgb <0.2,0.2,0.8>] [0.5 rgb 1] [1 rgb <0.8,0.2,0.2>] } scale 2 } }
sphere { <0, 0.9, 0>, 0.9 pigment { gradient y color_map { [0 rgb <1,1,0>] [1 rgb <0,0.5,1>] } scale 0.6 translate 0.3*y } }
