// prism: linear, quadratic, cubic and bezier splines, linear and conic sweeps, a loop with a hole, open.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
prism { linear_sweep linear_spline 0, 0.6, 10, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>, <0.3, 0.3>, <0.7, 0.3>, <0.7, 0.7>, <0.3, 0.7>, <0.3, 0.3>
  translate <-3, 0, 0> pigment { rgb <1, 0.5, 0.2> } }
prism { quadratic_spline 0, 1, 6, <0, 0.5>, <0.5, 0>, <1, 0.5>, <0.5, 1>, <0, 0.5>, <0.5, 0> translate <-1.6, 0, 0> pigment { rgb <0.3, 0.6, 1> } }
prism { cubic_spline 0, 0.8, 7, <0, 0.5>, <0.5, 0>, <1, 0.5>, <0.5, 1>, <0, 0.5>, <0.5, 0>, <1, 0.5> sturm translate <-0.3, 0, 0> pigment { rgb <0.4, 1, 0.4> } }
prism { bezier_spline 0, 1, 8, <0, 0>, <0.5, -0.3>, <1, 0.3>, <1, 1>, <1, 1>, <0.5, 1.3>, <0, 0.7>, <0, 0> translate <1, 0, -0.3> pigment { rgb <1, 1, 0.3> } }
prism { conic_sweep linear_spline 0, 1, 5, <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>
  rotate 180*x translate <2.7, 1, 0> pigment { rgb <1, 0.4, 0.8> } }
prism { linear_spline 0, 0.5, 4, <0, 0>, <1, 0>, <0.5, 1>, <0, 0> open translate <-0.5, 0, -2> pigment { rgb 0.8 } }
