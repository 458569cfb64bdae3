// isosurface: a too small max_gradient, where POV-Ray's per-thread "no root here" cache decides which pixels are drawn. One render thread: the isosurface cache makes multi-threaded POV-Ray renders vary.
// render: +WT1
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at 0 right 3.2*x up 2.4*y }
light_source { <-3, 5, -8> rgb 1 }
isosurface { function { sqrt(x*x + y*y + z*z) - 0.3 } translate <-0.8, 0.3, 0> pigment { rgb <1, 0.6, 0.2> } }
isosurface { function { sqrt(x*x + y*y + z*z) - 0.6 } max_gradient 0.3 translate <0.7, -0.2, 0> pigment { rgb <0.3, 0.6, 1> } }
isosurface { function { y - 0.4*sin(6*x) } contained_by { box { <-1.5, -1.1, -0.5>, <1.5, -0.6, 0.5> } } max_gradient 0.8 pigment { rgb <0.5, 1, 0.5> } }
