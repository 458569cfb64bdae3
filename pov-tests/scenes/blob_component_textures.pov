// blob component textures: pigment, texture and normal on components, mixed by their field (POV-Ray's Determine_Textures), components without one taking the blob's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.5 } }
blob { threshold 0.5
  sphere { <-0.8, 1, 0>, 1.2, 1 pigment { rgb <1, 0.2, 0.1> } }
  sphere { <0.8, 1, 0>, 1.2, 1 texture { pigment { rgb <0.1, 0.3, 1> } finish { phong 0.8 } } }
  cylinder { <0, 0.2, 0>, <0, 2, 0>, 0.5, 1 pigment { granite scale 0.3 } finish { specular 0.5 } }
  sphere { <0, 1, -0.7>, 0.6, -1 }
  sphere { <0, 2.2, 0>, 0.7, 1 }
  pigment { rgb <0.2, 1, 0.3> } finish { ambient 0.2 }
  rotate y*20 translate x*0.3
}
blob { threshold 0.6
  sphere { <2.5, 0.5, -1>, 0.8, 1 }
  sphere { <2.9, 0.9, -1>, 0.8, 1 normal { bumps 1 scale 0.1 } scale <1, 1.2, 1> }
  pigment { rgb 1 }
}
