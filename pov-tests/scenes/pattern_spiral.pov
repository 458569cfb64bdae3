// spiral1 and spiral2: arms, the default triangle wave, ramp_wave, a classic turbulence (it both moves the point and adds a value term) and a warp turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x*8 up y*6 }
#declare M = color_map { [0 rgb <0.1, 0.1, 0.5>] [0.5 rgb <1, 0.8, 0.2>] [1 rgb <0.9, 0.2, 0.1>] }
#declare F = finish { ambient 1 diffuse 0 }
box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> pigment { spiral1 3 color_map { M } } finish { F } translate <-2.7, 1.4, 0> }
box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> pigment { spiral1 -2 ramp_wave color_map { M } scale 0.5 } finish { F } translate <0, 1.4, 0> }
box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> pigment { spiral1 5 turbulence 0.3 color_map { M } } finish { F } translate <2.7, 1.4, 0> }
box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> pigment { spiral2 4 color_map { M } } finish { F } translate <-2.7, -1.4, 0> }
box { <-1.3, -1.3, 0>, <1.3, 1.3, 1> pigment { spiral2 2.7 warp { turbulence 0.2 } color_map { M } rotate 30*x } finish { F } translate <0, -1.4, 0> }
sphere { 0, 1.2 pigment { spiral1 2 frequency 2 color_map { M } } finish { F } translate <2.7, -1.4, 0> }
