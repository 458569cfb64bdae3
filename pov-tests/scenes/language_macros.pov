// Macros returning objects, values and block fragments; recursion.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#macro Tower(N, R)
  #if (N > 0)
    sphere { <0, N * 0.45, 0>, R }
    Tower(N - 1, R * 1.15)
  #end
#end
#macro Col(T) rgb <T, 0.5, 1 - T> #end
#macro Centre() <1.5, 0.5, 0>, 0.5 #end
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
union { Tower(4, 0.25) pigment { Col(0.8) } translate -1.5*x }
sphere { Centre() pigment { Col(0.1) } }
