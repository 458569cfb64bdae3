// tolerance: statistics (crand darkens each diffuse evaluation by a random amount; POV-Ray draws from one generator per render thread, so its noise depends on which thread renders which block)
// crand: the diffuse light of each light reduced by a random fraction of
// crand, on a sphere, a box and the floor (two lights).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-10, 20, -15> rgb 0.8 }
light_source { <10, 10, -10> rgb 0.4 }
sphere { <-1.2, 0.8, 0>, 0.8 pigment { rgb <1, 0.6, 0.3> } finish { crand 0.15 } }
box { <0.4, 0, -0.5>, <1.6, 1.2, 0.7> rotate 20*y pigment { rgb <0.4, 0.7, 1> } finish { crand 0.3 diffuse 0.8 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { crand 0.05 } }
