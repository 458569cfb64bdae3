// sky_sphere with a translation and a scale: the direction is inverse-transformed as a point; declared sky copied and extended.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0.5, 0> angle 90 }
#declare S = sky_sphere { pigment { onion color_map { [0 rgb <1, 0.3, 0.1>] [1 rgb <0.1, 0.3, 1>] } } scale 0.25 }
sky_sphere { S translate <0.3, 0, 0> }
background { rgb <0, 1, 0> }
