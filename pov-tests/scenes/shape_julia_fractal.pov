// julia_fractal: quaternion sqr and cube, hypercomplex sqr and reciprocal, slice, precision and max_iteration, transformations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0, 0> angle 55 }
light_source { <-4, 8, -6> rgb 1 }
light_source { <6, 2, -4> rgb 0.4 }
background { rgb <0.2, 0.25, 0.35> }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 } translate <-2.6, 1.2, 0> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 6 precision 20
  pigment { rgb <0.3, 0.6, 0.9> } rotate <20, 30, 0> translate <0, 1.2, 0> }
julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 15
  pigment { rgb <0.8, 0.65, 0.85> } scale 0.8 translate <2.6, 1.2, 0> }
julia_fractal { <0.4, 0.2, 0.3, -0.1> hypercomplex reciprocal max_iteration 6 precision 10
  pigment { rgb <0.5, 0.9, 0.4> } scale 0.5 translate <-1.4, -1.2, 0> }
julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex max_iteration 9 precision 20 slice <0, 0.2, 0, 1>, 0.1
  pigment { rgb <0.9, 0.5, 0.6> } scale <0.5, 0.8, 0.5> translate <1.4, -1.2, 0> }
