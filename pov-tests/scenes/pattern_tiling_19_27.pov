// tiling 19 to 27, one per box, each box at its own place in the plane (negative and positive coordinates), under a colour map that shows every tile kind's bevel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*4 up z*3 }
#declare Map = color_map { [0 rgb <1,0,0>] [0.2 rgb <1,1,0>] [0.4 rgb <0,1,0>] [0.6 rgb <0,1,1>] [0.8 rgb <0,0,1>] [1 rgb <1,0,1>] }
#for (I, 0, 8)
  #declare X = -2 + 4/3*mod(I, 3);
  #declare Z = 0.5 - div(I, 3);
  box { <X + 0.02, -1, Z - 0.48>, <X + 4/3 - 0.02, 0, Z + 0.48>
    pigment { tiling 19 + I color_map { Map } scale 0.15 translate <X*3.7, 0, Z*5.3> }
    finish { ambient 1 diffuse 0 } }
#end
