// brick with brick_size and mortar.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { brick rgb 0.8, rgb <0.7, 0.2, 0.1> brick_size <1, 0.4, 0.6> mortar 0.06 } finish { ambient 0.25 } }
sphere { <0, 0.9, 0.5>, 0.9 pigment { brick rgb 0.8, rgb <0.7, 0.2, 0.1> brick_size <1, 0.4, 0.6> mortar 0.06 } finish { ambient 0.25 phong 0.4 } }
