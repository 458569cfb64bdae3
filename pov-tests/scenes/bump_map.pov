// bump_map (bump_size inside and after the block, use_index, interpolate, map_type 1) and image_pattern (grey and use_alpha-less red).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 55 }
light_source { <-6, 7, -10> rgb 1 }
light_source { <8, -2, -6> rgb 0.4 }
#declare P = pigment { rgb <0.9, 0.85, 0.7> }
box { <-1.5, -1.2, -0.1>, <1.5, 1.2, 0.1> pigment { P }
  normal { bump_map { png "test.png" bump_size 2 } translate -0.5 scale 3 } translate <-3.4, 1.6, 0> }
box { <-1.5, -1.2, -0.1>, <1.5, 1.2, 0.1> pigment { P }
  normal { bump_map { png "test.png" use_index interpolate 2 } 0.02 translate -0.5 scale 3 } translate <0, 1.6, 0> }
box { <-1.5, -1.2, -0.1>, <1.5, 1.2, 0.1> pigment { P }
  normal { bump_map { png "Mount1.png" interpolate 4 } bump_size 4 translate -0.5 scale 3 } translate <3.4, 1.6, 0> }
sphere { 0, 1.3 pigment { P } normal { bump_map { png "plasma2.png" map_type 1 } 3 } translate <-3.4, -1.6, 0> }
box { <-1.5, -1.2, -0.1>, <1.5, 1.2, 0.1>
  pigment { image_pattern { png "test.png" } color_map { [0 rgb <0, 0, 0.4>] [1 rgb <1, 1, 0>] } translate -0.5 scale 3 }
  translate <0, -1.6, 0> }
box { <-1.5, -1.2, -0.1>, <1.5, 1.2, 0.1>
  pigment { image_pattern { png "mtmandj.png" use_alpha interpolate 2 } color_map { [0 rgb <0.5, 0, 0>] [1 rgb <0, 1, 0.5>] } translate -0.5 scale 3 }
  translate <3.4, -1.6, 0> }
