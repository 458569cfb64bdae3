// sky_sphere: a gradient layer under a transparent bozo layer, rotated, with emission; reflected in a mirror ball.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1.5, 0> angle 70 }
light_source { <3, 5, -4> rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.8, 0.6>] [0.5 rgb <0.2, 0.4, 1>] [1 rgb <0, 0, 0.3>] } }
  pigment { bozo scale 0.2 color_map { [0.4 rgbt 1] [0.7 rgbt <1, 1, 1, 0.2>] } }
  rotate 20*z
  emission 0.9
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
