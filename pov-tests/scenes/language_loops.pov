// #while and #for build rows of objects; #declare/#local inside loops.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
#declare I = 0;
#while (I < 7)
  sphere { <I - 3, 0.3, -1>, 0.3 pigment { rgb <I/6, 1 - I/6, 0.5> } }
  #declare I = I + 1;
#end
#for (J, 0, 6, 2)
  box { <J - 3.25, 0, 0.75>, <J - 2.75, 0.5 + J/6, 1.25> pigment { rgb <0.3, 0.5, 1> } }
#end
