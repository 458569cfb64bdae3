// direction, up and right given explicitly (square pixels, narrower view).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> direction 2*z up y right x*image_width/image_height }
light_source { <-3, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <1,0.4,0.2> } }
