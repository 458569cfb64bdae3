// caustics: the fake caustics of a transparent object's interior brighten
// its shadow where the surface faces the light (no caustics, 0.5 and 1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 50 }
light_source { <0, 20, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.8 } }
#declare Glass = texture { pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { specular 0.6 } }
sphere { <-2, 0, 0>, 0.8 texture { Glass } interior { ior 1.5 } }
sphere { <0, 0, 0>, 0.8 texture { Glass } interior { ior 1.5 caustics 0.5 } }
sphere { <2, 0, 0>, 0.8 texture { Glass } interior { ior 1.5 caustics 1 } }
