// Fresnel reflection needs the interior's ior.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.6, 0> }
light_source { <4, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.1 } finish { reflection { 0, 1 fresnel } } interior { ior 1.5 } }
