// lathe (linear, quadratic, cubic, bezier) and sor (closed and open), transformed, one in a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
lathe { linear_spline 5, <0, 0>, <0.6, 0>, <0.3, 0.6>, <0.5, 1.2>, <0, 1.3> translate -3*x pigment { rgb <1, 0.5, 0.2> } }
lathe { quadratic_spline 5, <0, -0.2>, <0, 0>, <0.6, 0.5>, <0.2, 1>, <0.4, 1.4> translate -1.5*x pigment { rgb <0.3, 0.6, 1> } }
lathe { cubic_spline 6, <0, -0.2>, <0.2, 0>, <0.6, 0.4>, <0.3, 0.8>, <0.5, 1.2>, <0, 1.4> sturm translate 0*x pigment { rgb <0.4, 1, 0.4> } }
lathe { bezier_spline 8, <0, 0>, <0.8, 0>, <0.8, 0.6>, <0.4, 0.7>, <0.4, 0.7>, <0, 0.8>, <0.5, 1.3>, <0.1, 1.4> scale <1, 1, 0.6> translate 1.5*x pigment { rgb <1, 1, 0.3> } }
sor { 7, <0, 0>, <0.3, 0>, <0.6, 0.4>, <0.2, 0.8>, <0.2, 1>, <0.4, 1.2>, <0.5, 1.3> translate <3, 0, 0> pigment { rgb <1, 0.4, 0.8> } finish { phong 0.5 } }
difference { sor { 6, <0, 0>, <0.5, 0>, <0.5, 0.5>, <0.3, 0.9>, <0.4, 1.2>, <0.5, 1.3> open } sphere { <0, 1, -0.4>, 0.4 }
  translate <-0.8, 0, -2> pigment { rgb <0.6, 0.8, 1> } }
