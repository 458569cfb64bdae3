// circular and oriented area lights, and area_illumination on a spotlight grid.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> }
light_source { <-2, 4, -2> rgb 0.6 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 circular orient }
light_source { <3, 3, 1> rgb 0.5 area_light <1, 0, 0>, <0, 1, 0>, 4, 4 circular }
light_source { <1, 5, -3> rgb 0.4 spotlight point_at <1, 0, 0> radius 20 falloff 30
  area_light <3, 0, 0>, <0, 0, 3>, 3, 3 area_illumination }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <1, 0.5, 0.5> } finish { phong 0.5 } }
