// interior_texture: open and cut objects show a different texture on
// their inside surfaces (an open cylinder, a sphere clipped open).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> angle 45 }
light_source { <-10, 20, -15> rgb 1 }
light_source { <5, 10, -20> rgb 0.4 }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.5 } }
cylinder { <-1.3, -1, 0>, <-1.3, 1, 0>, 0.8 open
  texture { pigment { rgb <1, 0.5, 0.2> } finish { phong 0.5 } }
  interior_texture { pigment { rgb <0.2, 0.5, 1> } } }
sphere { 0, 1
  clipped_by { plane { y, 0.3 } }
  texture { pigment { rgb <0.3, 0.9, 0.4> } }
  interior_texture { pigment { checker rgb 1 rgb <0.8, 0.1, 0.1> scale 0.2 } }
  rotate <-50, 0, 0> translate <1.3, 0.2, 0>
}
