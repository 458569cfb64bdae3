// Directives can split blocks: #if chooses the CSG keyword of one block.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Merged = 1;
camera { location <0, 2, -5> look_at <0, 0.7, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb 0.4 } }
#if (Merged) merge { #else union { #end
  sphere { <-0.4, 0.8, 0>, 0.7 } sphere { <0.4, 0.8, 0>, 0.7 }
  pigment { rgbf <0.5, 0.8, 1, 0.7> } }
