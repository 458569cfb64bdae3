// normal_map (two-entry blend, entries with their own warps and amounts), average with weights, a checker normal list, slope_map, and a fractal used as a normal (values sampled in double precision).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at 0 angle 52 }
light_source { <-6, 8, -10> rgb 1 }
light_source { <7, -3, -6> rgb 0.35 }
#declare P = pigment { rgb <0.85, 0.8, 0.7> }
#declare B = box { <-1.4, -1.1, -0.1>, <1.4, 1.1, 0.1> }
object { B pigment { P } normal { gradient x normal_map { [0.3 bumps 0.6 scale 0.2] [0.7 gradient y, 0.8 scallop_wave scale 0.3] } scale 2.5 } translate <-3.2, 1.5, 0> }
object { B pigment { P } normal { average normal_map { [1 gradient x, 4 triangle_wave scale 0.5] [3 gradient y, 4 triangle_wave scale 0.5] } } translate <0, 1.5, 0> }
object { B pigment { P } normal { checker normal { ripples 0.8 scale 0.2 }, normal { dents 0.9 scale 0.3 } scale 0.9 } translate <3.2, 1.5, 0> }
object { B pigment { P } normal { gradient x 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.7 } translate <-3.2, -1.3, 0> }
object { B pigment { P } normal { mandel 40 1.5 slope_map { [0 <0, 0>] [0.5 <0.5, 1>] [1 <1, 0>] } scale 0.9 } translate <0, -1.3, 0> }
object { B pigment { P } normal { spiral1 3 0.7 normal_map { [0 wrinkles 0.6 scale 0.3] [1 quilted 0.8 scale 0.25] } } translate <3.2, -1.3, 0> }
