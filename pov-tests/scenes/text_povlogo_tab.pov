// text { ttf … }: povlogo tab (matched against POV-Ray by the text helper's checks).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.5, -2.5> look_at <0.3, 0.4, 0> }
light_source { <2, 5, -10> rgb 1 }
text { ttf "povlogo.ttf" "P", 0.2, 0 pigment { rgb 1 } translate <-0.2, 0, 0> rotate <0,20,0> }
text { ttf "crystal.ttf" "\t!Tx", 0.1, 0.1 pigment { rgb <0,1,0> } translate <0.6, 0, -0.3> }
