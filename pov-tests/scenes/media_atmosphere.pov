// Atmospheric media: scattering lit by a spotlight (lit intervals and their ratio), media_attenuation on shadow rays, a shadowless light that does not light media, an object casting a shadow beam, and rays that miss everything (integrated to 2e10 with absorption).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -9> look_at <0, 1.5, 0> angle 55 }
light_source { <0, 6, 0> rgb 1 spotlight point_at <0, 0, 0> radius 15 falloff 22 tightness 5 media_attenuation on }
light_source { <3, 3, -8> rgb 0.3 shadowless }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } hollow }
box { <-0.6, 2.8, -0.6>, <0.6, 3, 0.6> pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <2, 0.8, 1>, 0.8 pigment { rgb <0.2, 0.5, 0.9> } }
media { scattering { 2, rgb 0.06 } absorption 0.002 intervals 4 samples 4 ratio 0.8 }
