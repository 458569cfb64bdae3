// image_map, bump_map and height_field from TGA, PPM and OpenEXR files (pov-tests/make-format-images.sh), one EXR with alpha and colours above 1, filter all and transmit all on an RGB image.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x*6 up y*4.5 }
background { rgb <0.2, 0.3, 0.2> }
light_source { <-3, 4, -6> rgb 1 }
#declare F = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { tga "formats.tga" } } finish { F } scale <1.8, 1.35, 1> translate <-2.9, 0.6, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "formats.tga" transmit all 0.6 filter all 0.2 } } finish { F } scale <1.2, 0.9, 1> translate <-2.6, 1.2, -0.5> }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "formats.ppm" interpolate 2 } } finish { F } scale <1.8, 1.35, 1> translate <-0.9, 0.6, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { exr "formats.exr" } } finish { F } scale <1.8, 1.35, 1> translate <1.1, 0.6, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { exr "formats_alpha.exr" } } finish { F } scale <1.8, 1.35, 1> translate <-2.9, -1.2, 0> }
box { 0, <1, 1, 0.1> pigment { rgb 0.8 } normal { bump_map { tga "formats.tga" bump_size 3 } } finish { ambient 0.2 diffuse 0.8 }
  scale <1.8, 1.35, 1> translate <-0.9, -1.2, 0> }
height_field { exr "formats.exr" smooth pigment { rgb <1, 0.8, 0.5> } finish { ambient 0.2 diffuse 0.8 }
  rotate -90*x scale <1.8, 1.35, 0.3> translate <1.1, -1.2, 0> }
height_field { ppm "formats.ppm" pigment { rgb <0.5, 0.8, 1> } finish { ambient 0.2 diffuse 0.8 }
  rotate -90*x scale <1.8, 0.6, 0.3> translate <-0.9, -2.15, 0> }
