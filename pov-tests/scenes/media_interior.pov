// Interior media (method 3): emission and absorption with a gradient density, isotropic and Henyey-Greenstein scattering lit by a point light (with shadows through the media), two media in one interior, a density_map, and a density_file with and without trilinear interpolation.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } hollow }
#declare Clear = material { texture { pigment { rgbt 1 } } }
box { <-1, 0, -1>, <1, 2, 1> material { Clear interior { media { emission <0.6, 0.4, 0.2> absorption <0.2, 0.5, 0.9>
  samples 6 aa_level 4 aa_threshold 0.02 density { gradient y color_map { [0 rgb 0.1] [0.6 rgb 1] [1 rgb 0.3] } scale 2 } } } }
  hollow translate <-3, 0, 1> }
sphere { <0, 1, 0>, 1 material { Clear interior {
  media { scattering { 1, rgb 0.4 } samples 5 density { spherical color_map { [0 rgb 0] [1 rgb 1] } } }
  media { scattering { 5, rgb <0.2, 0.3, 0.6> eccentricity 0.6 } intervals 2 density { bozo scale 0.4 } density { rgb 0.8 } } } }
  hollow }
box { <0, 0, 0>, <1, 1, 1> material { Clear interior { media { emission 1.5 density { density_file df3 "media_voxels.df3" interpolate 1 } } } }
  hollow scale 1.6 translate <2, 0.1, -0.8> }
box { <0, 0, 0>, <1, 1, 1> material { Clear interior { media { emission 1.5 method 2 samples 3 density { density_file df3 "media_voxels.df3" interpolate 0 } } } }
  hollow scale 1 translate <2.2, 1.8, 1> }
sphere { <-1.5, 2.6, 1.5>, 0.5 material { Clear interior { media { emission <0.3, 0.9, 0.6>
  density { gradient x density_map { [0 rgb 0] [0.5 rgb 1] [1 rgb 0.2] } scale 1 translate -0.5 } } } } hollow }
