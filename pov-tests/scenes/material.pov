// material: declared and inline materials with textures, interiors and transforms; a material identifier modified in place.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.7, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
#declare Glass = material {
  texture { pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { specular 0.6 reflection 0.1 } }
  interior { ior 1.5 } }
sphere { <-1.6, 1, 0>, 0.9 material { Glass } }
box { <-0.6, 0, -0.6>, <0.6, 1.4, 0.6> rotate 30*y
  material { Glass interior { ior 1.2 } texture { pigment { gradient y color_map { [0 rgbt <1, 0, 0, 1>] [1 rgbt <1, 0, 0, 0.5>] } } } } }
cylinder { <1.7, 0, 0>, <1.7, 1.6, 0>, 0.7 pigment { rgb 0.8 }
  material { texture { pigment { checker rgb <0.2, 0.4, 1> rgb 1 } } scale 0.25 rotate 20*z } }
