// mandel (default map, exponents 3 and 6), julia with interior and exterior colouring types, magnet 1 mandel and magnet 2 julia.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x*8 up y*6 }
#declare M = color_map { [0 rgb 0] [0.3 rgb <0.2, 0.5, 1>] [0.6 rgb <1, 0.9, 0.3>] [1 rgb <0.8, 0.1, 0.1>] }
#declare F = finish { ambient 1 diffuse 0 }
#declare B = box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> }
object { B pigment { mandel 60 translate <0.5, 0, 0> scale 0.8 } finish { F } translate <-2.7, 1.4, 0> }
object { B pigment { mandel 40 exponent 3 color_map { M } scale 0.9 } finish { F } translate <0, 1.4, 0> }
object { B pigment { mandel 30 exponent 6 exterior 2, 0.3 interior 1, 1 color_map { M } scale 0.9 } finish { F } translate <2.7, 1.4, 0> }
object { B pigment { julia <0.353, 0.288>, 40 interior 6, 2 exterior 7, 3 color_map { M } scale 0.8 } finish { F } translate <-2.7, -1.4, 0> }
object { B pigment { magnet 1 mandel 30 exterior 6, 0.05 color_map { M } translate <-1.4, 0, 0> scale 0.5 } finish { F } translate <0, -1.4, 0> }
object { B pigment { magnet 2 julia <0.5, 0.2>, 25 interior 4, 1 exterior 8, 4 color_map { M } scale 0.7 } finish { F } translate <2.7, -1.4, 0> }
