// pigment average: map entries mixed by their weights; with a warp on the average pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
light_source { <0, 5, -10> rgb 1 }
plane { z, 0 pigment { average pigment_map {
    [1 gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }]
    [3 checker rgb 1 rgb 0 scale 0.5]
    [0.5 bozo scale 0.3] } turbulence 0.2 } }
