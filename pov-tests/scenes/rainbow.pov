// rainbow: colour map, width, arc and falloff angles, over a sky and fading with distance over a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -10> look_at <0, 8, 20> angle 90 }
light_source { <0, 10, -20> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { rgb 0.4 } hollow }
rainbow {
  angle 42.5 width 5 distance 1e3 direction <-0.2, -0.2, 1>
  arc_angle 120 falloff_angle 30
  color_map { [0 rgbf <1, 0, 0, 0.5>] [0.5 rgbt <0, 1, 0, 0.3>] [1 rgbf <0, 0, 1, 0.5>] }
}
