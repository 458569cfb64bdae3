// shadowless replaces the light type: a fill spotlight lights everything, a later spotlight casts shadows again.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0.5, 0> }
light_source { <0, 6, 0> rgb 0.5 spotlight point_at <5, 0, 5> radius 5 falloff 10 shadowless }
light_source { <3, 6, -3> rgb 0.6 shadowless spotlight point_at <0, 0, 0> radius 20 falloff 30 }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.5, 1, 0.5> } finish { phong 1 } }
