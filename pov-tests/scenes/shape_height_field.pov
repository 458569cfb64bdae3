// height_field: palette PNG (hierarchy blocks), smooth, grey PNG with water_level, Fractint pot, function grids (float and pigment), clipped_by and CSG intersection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -9> look_at <0, 0, 0.3> angle 50 }
light_source { <5, 12, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
// Palette heights (index·256), faceted.
height_field { png "plasma2.png" translate <-0.5, 0, -0.5> scale <3, 1, 3> translate <-3.4, 0, 1.8>
  pigment { rgb <0.9, 0.6, 0.3> } }
// The same, smooth.
height_field { png "plasma2.png" smooth translate <-0.5, 0, -0.5> scale <3, 1, 3> translate <0, 0, 1.8>
  pigment { rgb <0.5, 0.8, 0.4> } finish { phong 0.4 } }
// 8-bit grey with a water level, no hierarchy.
height_field { png "Mount1.png" water_level 0.2 hierarchy off translate <-0.5, 0, -0.5> scale <3, 0.8, 3>
  translate <3.4, 0, 1.8> pigment { gradient y color_map { [0 rgb <0.2, 0.4, 0.9>] [1 rgb 1] } scale 0.8 } }
// A Fractint continuous-potential file (GIF of double width).
height_field { pot "mtmand.pot" smooth translate <-0.5, 0, -0.5> scale <3, 0.6, 3> translate <-3.4, 0, -1.8>
  pigment { rgb <0.9, 0.3, 0.5> } }
// A float function sampled on a 40×30 grid, clipped by a sphere.
height_field { function 40, 30 { 0.5 + 0.4*sin(x*9)*cos(y*7) } translate <-0.5, 0, -0.5> scale <3, 0.7, 3>
  clipped_by { sphere { 0, 1.4 } } translate <0, 0, -1.8> pigment { rgb <0.8, 0.8, 0.3> } }
// A pigment function (greyed as POV-Ray greys 16-bit colours) in a CSG intersection.
intersection {
  height_field { function 25, 25 { pigment { onion color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.6>] } scale 0.3 } }
    translate <-0.5, 0, -0.5> scale <3, 0.9, 3> }
  box { <-1.2, -1, -1.2>, <1.2, 2, 1.2> }
  translate <3.4, 0, -1.8> pigment { rgb <0.4, 0.9, 0.9> } }
