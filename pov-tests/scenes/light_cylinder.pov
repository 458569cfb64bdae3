// cylinder lights: parallel beams with radius, falloff and tightness; shadows stay parallel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -7> look_at <0, 0, 0> }
light_source { <-1.5, 6, -2> rgb 1 cylinder point_at <-1.5, 0, 0> radius 1 falloff 1.6 tightness 2 }
light_source { <2, 6, 0> rgb <1, 0.6, 0.3> cylinder point_at <2, 0, 0> }
light_source { <0, 10, -10> rgb 0.15 }
plane { y, 0 pigment { rgb 1 } }
sphere { <-1.5, 0.5, -0.6>, 0.4 pigment { rgb <0.3, 0.6, 1> } }
box { <1.8, 0, -0.2>, <2.2, 1, 0.2> pigment { rgb <0.4, 1, 0.4> } }
