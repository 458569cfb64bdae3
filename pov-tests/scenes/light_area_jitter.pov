// tolerance: close (jittered area light samples are random)
// render: +WT1
// area_light with jitter: soft shadow edges dithered by random sample positions.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> }
light_source { <-1, 5, -1> rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 jitter adaptive 1 }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.8, 0.4> } }
