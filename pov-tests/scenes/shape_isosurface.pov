// isosurface: box and sphere containers, closed and open, transforms, evaluate, CSG, clipped roots with all_intersections. One render thread: the isosurface cache makes multi-threaded POV-Ray renders vary.
// render: +WT1
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0.4, 4.5, -7.5> look_at <0.4, 0.8, -0.6> angle 55 }
light_source { <4, 8, -5> rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb 0.5 } }
// A noisy sphere in a box.
isosurface { function { f_sphere(x, y, z, 0.9) + f_noise3d(x*4, y*4, z*4)*0.25 }
  contained_by { box { -1.2, 1.2 } } max_gradient 3.5
  translate <-2.6, 1.1, 0> pigment { rgb <1, 0.55, 0.2> } finish { phong 0.5 } }
// A cylinder cut by its container: the closed box faces are drawn.
isosurface { function { x*x + z*z - 0.5 } contained_by { box { <-1, 0, -1>, <1, 1.4, 1> } }
  scale <0.8, 1, 0.8> rotate 25*y translate <0, 0, 1.5> pigment { rgb <0.3, 0.6, 1> } }
// The same, open: the inside shows through the missing ends.
isosurface { function { x*x + z*z - 0.5 } contained_by { box { <-1, 0, -1>, <1, 1.4, 1> } } open
  rotate <-40, 0, 0> translate <2.6, 0.4, 0.5> pigment { rgb <0.4, 1, 0.4> } }
// A wavy slab in a sphere container, with evaluate.
isosurface { function { y - 0.3*sin(4*x)*cos(3*z) } contained_by { sphere { 0, 0.9 } }
  evaluate 1, 1.2, 0.95
  translate <-0.6, 0.9, -2> pigment { rgb <1, 0.3, 0.6> } }
// Inverted in a difference, with a threshold.
difference { box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> }
  isosurface { function { f_torus(x, y, z, 0.5, 0.2) } threshold 0.05 contained_by { box { -1, 1 } } max_gradient 1.2
    translate <0, 1, 0> }
  translate <1.2, 0, -2.3> pigment { rgb <1, 0.9, 0.3> } }
// A slab with all its roots, clipped.
isosurface { function { abs(z - 0.3*x) - 0.4 } all_intersections
  clipped_by { plane { -z, 0 } } translate <3.4, 1.8, -1> pigment { rgb <0.7, 0.7, 1> } }
