// texture_map, checker textures and average: whole textures (with their own finish, reflection and normals) blended.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 texture { checker texture { pigment { rgb 0.9 } } texture { pigment { rgb <0.3, 0.4, 0.6> } finish { reflection 0.3 } } } }
sphere { <-1.6, 1, 0>, 1
  texture { gradient y turbulence 0.3
    texture_map {
      [0.3 pigment { rgb <1, 0.2, 0.1> } finish { phong 0.9 }]
      [0.7 pigment { rgbt <0.2, 0.5, 1, 0.6> } normal { bumps 0.8 scale 0.2 }]
    }
    scale 0.8 rotate 20*z } }
box { <0.6, 0, -0.8>, <2.4, 1.6, 0.8>
  texture { average texture_map {
      [1 pigment { rgb <1, 1, 0> } finish { ambient 0.3 }]
      [2 pigment { marble color_map { [0 rgb 0.1] [1 rgb 1] } scale 0.5 } normal { dents 0.5 scale 0.3 }]
    } } rotate 25*y }
