// mesh: flat and smooth triangles, per-triangle textures and texture_list, a transformed instance, inside_vector in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
#declare R = texture { pigment { rgb <1, 0.3, 0.2> } }
#declare G = texture { pigment { rgb <0.3, 1, 0.3> } }
#declare B = texture { pigment { rgb <0.3, 0.4, 1> } finish { phong 0.7 } }
#declare Pyramid = mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.5, 0> texture { R } }
  smooth_triangle { <1, 0, -1>, <1, 0.3, -0.3>, <1, 0, 1>, <1, 0.3, 0.3>, <0, 1.5, 0>, <0, 1, 0> texture_list { R G B } }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> texture { G } }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 1.5, 0> texture { B } }
  triangle { <-1, 0, -1>, <1, 0, -1>, <1, 0, 1> } triangle { <-1, 0, -1>, <1, 0, 1>, <-1, 0, 1> }
  inside_vector y
}
object { Pyramid translate -1.8*x }
object { Pyramid scale <0.8, 1.2, 0.8> rotate 30*y translate 0.6*z pigment { rgb 0.7 } }
difference { object { Pyramid } sphere { <0, 1, -0.6>, 0.6 } rotate -20*y translate 1.8*x pigment { rgb <1, 1, 0.4> } }
