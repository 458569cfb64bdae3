// parametric: a torus from u and v, a wavy sheet with precompute, and a
// transformed shell in a sphere container.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
parametric {
  function { cos(u) * (1 + 0.35 * cos(v)) }
  function { 0.35 * sin(v) }
  function { sin(u) * (1 + 0.35 * cos(v)) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-1.4, -0.4, -1.4>, <1.4, 0.4, 1.4> } }
  max_gradient 2
  accuracy 0.01
  translate <-1.8, 0.4, 0>
  pigment { rgb <1, 0.4, 0.2> } finish { phong 0.6 }
}
parametric {
  function { u }
  function { 0.2 * sin(3 * u) * cos(2 * v) }
  function { v }
  <-1, -1>, <1, 1>
  contained_by { box { <-1, -0.3, -1>, <1, 0.3, 1> } }
  max_gradient 1.5
  accuracy 0.006
  precompute 10, x, y, z
  rotate -30*x translate <1.6, 1, 0>
  pigment { rgb <0.2, 0.7, 1> }
}
parametric {
  function { 0.6 * sin(u) * cos(v) }
  function { 0.6 * cos(u) }
  function { 0.6 * sin(u) * sin(v) }
  <0, 0>, <pi, 2 * pi>
  contained_by { sphere { 0, 0.7 } }
  max_gradient 1.2
  scale <1, 1.5, 1> translate <0, 1, -1.5>
  pigment { rgb <0.4, 1, 0.3> }
}
