// uv_mapping on boxes (POV-Ray's cube unfolding), tori, an ovus, and shapes
// without their own uv coordinates (a cylinder and a plane use the hit's
// world x and y).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-10, 20, -15> rgb 1 }
#declare Grid = pigment { uv_mapping checker rgb <1,0.25,0.1> rgb <0.95,0.95,0.8> scale <0.0625, 0.0833333, 1> }
box { -1, 1 pigment { Grid } rotate <20, 35, 0> translate <-2.3, 0.4, 0> }
box { <0,0,0>, <1,2,0.5> texture { uv_mapping pigment { gradient x color_map { [0 rgb <0,0.3,1>] [1 rgb <1,1,0>] } } } rotate <0, -30, 10> translate <-0.6, -0.4, -1.5> }
torus { 0.8, 0.3 pigment { uv_mapping checker rgb <0.1,0.6,0.2> rgb 1 scale <0.05, 0.125, 1> } rotate <-50, 0, 10> translate <0.5, 0.5, 0.5> }
ovus { 0.7, 0.5 pigment { uv_mapping checker rgb <0.7,0.1,0.6> rgb 1 scale <0.0625, 0.1, 1> } rotate 20*z translate <2.4, -0.2, 0> }
cylinder { <0,-1,0>, <0,1,0>, 0.4 uv_mapping pigment { checker rgb 0.2 rgb <1,0.6,0.1> scale 0.25 } translate <1.2, 0, -1.8> }
plane { y, -1.2 pigment { uv_mapping checker rgb 0.4 rgb 0.8 scale 0.5 } }
