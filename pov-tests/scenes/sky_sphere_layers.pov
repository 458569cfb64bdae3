// sky_sphere layers with filter and transmit over a partly transparent background (3.7 rule).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> angle 100 }
background { rgbt <0.2, 0.5, 0.2, 0.5> }
sky_sphere {
  pigment { gradient x color_map { [0 rgbf <1, 0.2, 0.2, 0.8>] [1 rgbt <0.2, 0.2, 1, 0.7>] } }
  pigment { gradient y color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbft <1, 1, 0, 0.3, 0.3>] } }
}
