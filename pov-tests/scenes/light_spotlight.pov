// spotlight: radius, falloff, tightness, point_at; a second spot with falloff < radius.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> }
light_source { <-2, 5, 0> rgb <1, 0.9, 0.7> spotlight radius 12 falloff 25 tightness 5 point_at <-2, 0, 0> }
light_source { <2, 5, 0> rgb <0.6, 0.8, 1> spotlight point_at <2.5, 0, 0.5> radius 15 falloff 10 }
light_source { <0, 8, -8> rgb 0.2 spotlight radius 100 falloff 120 tightness 2 point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.6, 0>, 0.6 pigment { rgb <1, 0.3, 0.3> } finish { phong 0.8 } }
