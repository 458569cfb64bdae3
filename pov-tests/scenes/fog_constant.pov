// constant fog with filter and transmit; objects fade with distance, the sky takes the fog colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 1, 0> }
light_source { <3, 5, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
#declare I = 0;
#while (I < 6)
  sphere { <-3 + I * 1.5, 0.5, I * 3>, 0.5 pigment { rgb <1, 0.4, 0.2> } }
  #declare I = I + 1;
#end
fog { distance 8 rgbf <0.7, 0.8, 1, 0.3> }
fog { distance 20 color rgbt <1, 0.9, 0.7, 0.4> }
