// conserve_energy takes the reflected energy from the transmitted light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.6, 0> }
light_source { <4, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { rgbt <1,1,1,1> } finish { reflection 0.5 conserve_energy } }
sphere { <1, 0.8, 0>, 0.8 pigment { rgbt <1,1,1,1> } finish { reflection 0.5 } }
