// image_map: planar (default and repeat/offset), spherical, cylindrical and torus maps, once, interpolate 2/3/4, filter all and transmit by palette index, an RGB PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 60 }
light_source { <-5, 8, -10> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
#declare F = finish { ambient 0.3 diffuse 0.7 }
// Planar, tiled, and the same shifted and repeated.
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" } translate -0.5 scale 1.6 }
  finish { F } translate <-4.2, 2.2, 0> }
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" repeat <2, 1.5> offset <0.25, 0.1> } }
  finish { F } translate <-1.4, 2.2, 0> }
// Once, with the background showing around it, bilinear.
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" once interpolate 2 } scale 1.2 translate <-0.5, -0.5, 0> }
  finish { F } translate <1.4, 2.2, 0> }
// Normalised-distance and bicubic interpolation, zoomed in.
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" interpolate 4 } scale 12 translate <-4, -6, 0> }
  finish { F } translate <4.2, 2.2, 0> }
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" interpolate 3 } scale 12 translate <-4, -6, 0> }
  finish { F } translate <-4.2, -0.3, 0> }
// Spherical, cylindrical and torus mapping.
sphere { 0, 1.1 pigment { image_map { png "test.png" map_type 1 } } finish { F } rotate <20, 30, 0> translate <-1.4, -0.3, 0> }
cylinder { -y, y, 0.9 pigment { image_map { png "test.png" map_type 2 } scale <1, 2, 1> translate -y } finish { F }
  rotate <10, 40, 0> translate <1.4, -0.3, 0> }
torus { 1, 0.35 pigment { image_map { png "test.png" map_type 5 } } finish { F } rotate <-60, 0, 0> translate <4.2, -0.3, 0> }
// Transparency: filter all on every palette entry, transmit on one index.
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "test.png" filter all 0.4 transmit 1, 0.9 } translate -0.5 scale 2 }
  finish { F } translate <-2.8, -2.8, 0> }
// A grey PNG with a gamma chunk, on a plane behind.
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { png "Mount1.png" interpolate 2 } translate -0.5 scale 2 }
  finish { F } translate <0, -2.8, 0> }
box { <-1.2, -1, -0.1>, <1.2, 1, 0.1> pigment { image_map { gif "mtmand.pot" } translate -0.5 scale 2 }
  finish { F } translate <2.8, -2.8, 0> }
