// caustics: the fake caustics of a transparent object's interior brighten
// its shadow where the surface faces the light (no caustics, 0.5, and 1 on a
// bumpy sphere, whose perturbed normals shape the light). The camera is
// inside a bumpy, filtering ceiling of ior 1.1 (a plane), so rays leaving it
// at a slant are totally reflected, kept on the camera's side of the
// unperturbed surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.8, 0> angle 60 }
light_source { <0, 20, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.8 } }
plane { y, 6 hollow pigment { rgbf <0.7, 0.7, 1, 0.9> } interior { ior 1.1 caustics 1 } normal { bumps 0.5 } }
#declare Glass = texture { pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { specular 0.6 } }
sphere { <-2, 0, 0>, 0.8 texture { Glass } interior { ior 1.5 } }
sphere { <0, 0, 0>, 0.8 texture { Glass } interior { ior 1.5 caustics 0.5 } }
sphere { <2, 0, 0>, 0.8 texture { Glass normal { bumps 0.6 scale 0.2 } } interior { ior 1.5 caustics 1 } }
