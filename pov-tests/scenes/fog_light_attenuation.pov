// media_attenuation: fog dims a distant light and shadows through a transparent hollow sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> }
light_source { <20, 30, -10> rgb 40 media_attenuation on }
light_source { <-20, 30, -10> rgb 0.5 }
fog { distance 15 rgb <0.4, 0.5, 0.6> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.4 } hollow }
sphere { <0, 1, 0>, 1 pigment { rgbf <0.5, 1, 0.5, 0.8> } hollow }
