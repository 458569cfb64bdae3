// text { ttf … }: charsets (matched against POV-Ray by the text helper's checks).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1, 0.5, -3> look_at <1, 0.3, 0> }
light_source { <-5, 10, -10> rgb 1 }
text { internal 1 "" 1, 0 pigment { rgb 1 } }
text { internal 2 "Int2" 0.1, 0 pigment { rgb <1,0,0> } translate <-1,0.8,0> }
text { internal 0 "a" 0.1, 0 pigment { rgb <0,1,0> } translate <1,0.8,0> }
text { ttf "cyrvetic.ttf" chr(200) 0.1, 0 pigment { rgb <0,0,1> } translate <2,0.8,0> }
text { ttf "timrom.ttf" concat("x", chr(1), chr(202), "\u00E9") 0.5, -0.05 pigment { rgb <1,1,0> } rotate <0,30,0> translate <-1,-0.6,0> }
intersection { text { ttf "crystal.ttf" "OX" 2, 0 } box { <0.2,-1,0.5>, <2,0.4,1.5> } pigment { rgb <0,1,1> } translate <0.8,-0.7,0> }
