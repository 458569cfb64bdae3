// Facing mirrors: max_trace_level limits the number of bounces.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 1, -2> look_at <0.4, 1, 3> }
light_source { <0, 4, 0> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
plane { z, 3 pigment { rgb 0.2 } finish { reflection 0.8 } }
plane { -z, 3 pigment { rgb 0.2 } finish { reflection 0.8 } }
sphere { <1, 1, 1>, 0.5 pigment { rgb <1, 0.3, 0.2> } }
