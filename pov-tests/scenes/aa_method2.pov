// render: +AM2 +A0.2
// Anti-aliasing method 2: recursive subdivision of pixel corners.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> angle 60 }
light_source { <5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } finish { reflection 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgbt <1, 1, 1, 0.8> } interior { ior 1.4 } finish { phong 0.8 } }
