// A declared object instanced several times with its own transformations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Piece = union { box { <-0.3, 0, -0.3>, <0.3, 0.8, 0.3> } sphere { <0, 0.8, 0>, 0.3 } pigment { rgb <1, 0.6, 0.3> } }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
object { Piece translate <-1.5, 0, 0> }
object { Piece rotate 30*z translate <0, 0.1, 0> }
object { Piece scale <1, 1.6, 1> translate <1.5, 0, 0> pigment { rgb <0.3, 0.6, 1> } }
