// Rays continuing straight through a surface (relative ior 1) keep their
// trace level, so inner reflections of a clear sphere run out of levels.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 1, -4> look_at <0, 0.8, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb <0.8, 0.3, 0.2> } }
sphere { <-0.9, 0.8, 0>, 0.8 pigment { rgbt 1 } finish { ambient 0 diffuse 0 reflection 0.5 } }
sphere { <0.9, 0.8, 0>, 0.8 pigment { rgbt <1, 1, 1, 0.7> } finish { reflection 0.3 } }
