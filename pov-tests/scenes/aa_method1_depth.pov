// render: +A0.1 +R4 -J
// Anti-aliasing method 1 without jitter, depth 4 (16 samples plus the centre).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> direction z up 4*y right 4*x }
plane { z, 0 pigment { checker rgb <1, 0.2, 0.1> rgb <0, 0.3, 1> rotate 20*z scale 0.7 } finish { ambient 1 diffuse 0 } }
