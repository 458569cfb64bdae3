// ground fog (fog_type 2) with offset, altitude, a tilted up vector and turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <3, 5, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
box { <-1, 0, 2>, <1, 4, 3> pigment { rgb <0.3, 0.6, 1> } }
fog { fog_type 2 distance 3 rgb <0.9, 0.9, 1> fog_offset 0.5 fog_alt 0.6
  turbulence 0.8 octaves 4 omega 0.6 lambda 2.5 turb_depth 0.4 up <0.1, 1, 0> rotate 5*z }
