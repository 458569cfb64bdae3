// looks_like: the light is visible as an object that casts no shadow; moves with the light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 1, 0> }
light_source { <0, 0, 0> rgb 1
  looks_like { sphere { 0, 0.3 pigment { rgb <1, 1, 0.6> } finish { ambient 1 diffuse 0 } } }
  translate <-1, 2, 0> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 } }
sphere { <1, 0.6, 0>, 0.6 pigment { rgb <0.4, 0.6, 1> } }
