// A glass sphere on a checkered floor, a red ball behind it, and a mirror
// box: refraction, reflection, coloured shadows and CSG. Needs no include files.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 1.6, -4.5> look_at <0, 0.8, 0> angle 55 right x*image_width/image_height }
light_source { <5, 8, -6> rgb 1 }
light_source { <-6, 5, -3> rgb <0.35, 0.35, 0.45> shadowless }
background { rgb <0.55, 0.65, 0.85> }

plane { y, 0 pigment { checker rgb 1 rgb <0.15, 0.25, 0.6> } finish { reflection 0.15 } }

sphere { <0, 1, 0>, 1
  pigment { rgbf <0.95, 1, 0.95, 0.92> }
  finish { phong 0.9 phong_size 120 reflection { 0.02, 0.6 fresnel } }
  interior { ior 1.5 fade_distance 2 fade_power 2 fade_color <0.6, 0.9, 0.7> } }

sphere { <1.6, 0.5, 1.8>, 0.5 pigment { rgb <1, 0.3, 0.2> } finish { specular 0.6 roughness 0.02 } }

difference {
  box { <-1, 0, -1>, <1, 1.6, 1> }
  sphere { <0, 1.6, -1>, 0.9 }
  pigment { rgb 0.2 }
  finish { reflection { 0.8 metallic } }
  rotate 25*y translate <-2.4, 0, 1.6> }
