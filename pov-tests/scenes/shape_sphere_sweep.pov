// sphere_sweep: linear (growing and shrinking radii), Catmull-Rom, B-spline,
// a non-uniformly scaled one (stored transformation) and one in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 1, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere_sweep { linear_spline 4, <-3.5, 0.3, 0>, 0.3, <-2.8, 1.6, 0>, 0.15, <-2, 0.6, -0.5>, 0.4, <-1.6, 2, 0.3>, 0.1
  pigment { rgb <1, 0.4, 0.2> } finish { phong 0.8 } }
sphere_sweep { cubic_spline 6, <-1.5, 0, 0>, 0.2, <-1, 0.4, 0>, 0.2, <0, 1.8, 0>, 0.35, <0.7, 0.6, -0.4>, 0.2, <1.2, 1.4, 0>, 0.25, <2, 2, 0>, 0.2
  pigment { rgb <0.2, 0.7, 1> } }
sphere_sweep { b_spline 5, <1.5, 0.2, 0>, 0.3, <2.2, 1.5, 0>, 0.3, <3, 0.4, -0.3>, 0.2, <3.6, 1.8, 0>, 0.3, <3.8, 0.3, 0>, 0.2
  tolerance 1e-4 pigment { rgb <0.4, 1, 0.3> } }
sphere_sweep { linear_spline 2, <-0.5, 0, 0>, 0.3, <0.5, 0, 0>, 0.2 scale <1, 2, 1> rotate 30*y translate <-1.8, 0.6, -2.2>
  pigment { rgb <1, 1, 0.3> } }
difference {
  sphere_sweep { cubic_spline 5, <0, 0, 0>, 0.2, <0.6, 0.5, 0>, 0.35, <1.2, 0.3, 0>, 0.3, <1.8, 0.6, 0>, 0.25, <2.4, 0.2, 0>, 0.2 }
  box { <0, 0.4, -1>, <3, 2, 0> }
  translate <0, 0.2, -2.5> pigment { rgb <1, 0.5, 1> } }
