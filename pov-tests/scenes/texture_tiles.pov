// tiles { texture … tile2 texture … }: a checker of two (layered) textures, the first on checker's odd squares, with the texture's transformations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at 0 }
light_source { <3, 5, -4> rgb 1 }
plane { y, 0 texture { tiles {
    texture { pigment { rgb <1, 0, 0> } } texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [1 rgb 1] } scale 0.3 } }
    tile2 texture { pigment { rgb <0, 0, 1> } finish { phong 0.5 } } }
  scale 0.7 rotate 20*y } }
