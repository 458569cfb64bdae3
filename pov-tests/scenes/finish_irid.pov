// irid: thin-film interference on each light's diffuse and highlights and on reflections, with thickness, turbulence and a custom irid_wavelength.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength rgb <0.6, 0.5, 0.45> }
camera { location <0, 1.5, -7> look_at <0, 0.6, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 3, -4> rgb 0.5 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <-2.2, 1, 0>, 1 pigment { rgb 0.7 } finish { irid { 0.4 thickness 0.5 } } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.2, 0.3, 0.6> } finish { phong 0.8 irid { 0.6 thickness 1.5 turbulence 0.6 } } }
sphere { <2.2, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.6 specular 0.5 irid { 0.5 thickness 3 } } }
