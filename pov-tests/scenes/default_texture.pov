// Objects without a texture are black; #default changes the default texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.7, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgb <0.3, 0.5, 0.7> }
sphere { <-1, 0.7, 0>, 0.6 }
#default { pigment { rgb <1, 0.8, 0.2> } finish { ambient 0.3 phong 0.5 } }
sphere { <1, 0.7, 0>, 0.6 }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
