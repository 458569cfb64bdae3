// Warps: repeat with offset and flip, black_hole (inverse, repeat with turbulence), cylindrical, spherical and toroidal (orientation, dist_exp, major_radius) and planar; warp order against transformations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x*8 up y*6 }
#declare F = finish { ambient 1 diffuse 0 }
#declare B = box { <-1.3, -0.85, 0>, <1.3, 0.85, 1> }
#declare C = pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.3, 0.6> scale 0.25 }
object { B pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } warp { repeat x*0.5 offset y*0.3 flip y } scale 0.7 } finish { F } translate <-2.7, 2, 0> }
object { B pigment { C warp { black_hole <0, 0, 0>, 0.8 falloff 3 strength 0.75 inverse } } finish { F } translate <0, 2, 0> }
object { B pigment { C warp { black_hole <0.15, 0.125, 0>, 0.3 falloff 4 repeat <0.8, 0.8, 0> turbulence <0.2, 0.2, 0> } } finish { F } translate <2.7, 2, 0> }
object { B pigment { C warp { cylindrical orientation y dist_exp 1 } scale 0.5 } finish { F } translate <-2.7, 0, 0> }
object { B pigment { C warp { spherical } scale <0.1, 0.2, 1> } finish { F } translate <0, 0, 0> }
object { B pigment { C warp { toroidal major_radius 0.6 orientation <0, 1, 1> } scale 0.15 } finish { F } translate <2.7, 0, 0> }
object { B pigment { C warp { planar y, 0.3 } } finish { F } rotate 20*x translate <-2.7, -2, 0> }
object { B pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } scale 2 warp { repeat x*0.5 } } finish { F } translate <0, -2, 0> }
object { B pigment { C warp { repeat y*0.6 flip x } warp { black_hole 0, 0.5 } rotate 30*z } finish { F } translate <2.7, -2, 0> }
