// triangle and smooth_triangle: flat, smooth (interpolated normals), transformed (scale renormalises the normals).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
triangle { <-3, 0, 0>, <-1.5, 2, 0.5>, <-1, 0.2, -0.5> pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
smooth_triangle { <-0.8, 0.1, 0>, <-0.3, 0.2, -1>, <0.8, 0.1, 0>, <0.3, 0.2, -1>, <0, 1.8, 0.3>, <0, 1, -0.3>
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.8 phong_size 20 } }
smooth_triangle { <0, 0, 0>, <-0.5, 0, -1>, <1, 0, 0>, <0.5, 0, -1>, <0.5, 1, 0>, <0, 0.5, -1>
  scale <1.5, 2, 1> rotate 20*y translate <1.2, 0.1, 0> pigment { rgb <0.4, 1, 0.4> } finish { specular 0.6 } }
