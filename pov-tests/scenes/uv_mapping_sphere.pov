// uv_mapping on spheres: longitude and latitude of the direction from the
// centre, taken before the object's transformations (a plain sphere, a
// moved and rotated one with object-level uv_mapping, and an ellipsoid).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.3, 0> angle 50 }
light_source { <-10, 20, -15> rgb 1 }
sphere { 0, 1 pigment { uv_mapping checker rgb <1,0.2,0.1> rgb 1 scale <0.0625, 0.125, 1> } translate <-2.2, 0.3, 0> }
sphere { <0.5, 0, 0>, 0.8 uv_mapping pigment { gradient x color_map { [0 rgb <0,0.4,1>] [1 rgb <1,1,0>] } } rotate <20, 40, 0> translate <-0.5, 0.3, 0> }
sphere { 0, 1 texture { uv_mapping pigment { hexagon rgb 1 rgb <0.8,0.1,0.5> rgb <0.1,0.7,0.3> scale 0.05 } } scale <1, 1.5, 0.7> rotate 30*z translate <2, 0.3, 0> }
plane { y, -1.3 pigment { rgb 0.5 } }
