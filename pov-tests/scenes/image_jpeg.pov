// tolerance: close (JPEG decoders differ: POV-Ray's libjpeg and the image crate upsample chroma differently, up to 2 levels)
// image_map from a JPEG file (pov-tests/make-format-images.sh).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x*2 up y*1.5 }
box { 0, <1, 1, 0.1> pigment { image_map { jpeg "formats.jpg" } } finish { ambient 1 diffuse 0 } scale <1.8, 1.35, 1> translate <-0.9, -0.675, 0> }
