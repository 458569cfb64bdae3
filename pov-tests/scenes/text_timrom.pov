// text { ttf … }: timrom (matched against POV-Ray by the text helper's checks).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 1, -4> look_at <1.5, 0.3, 0> }
light_source { <-5, 10, -10> rgb 1 }
light_source { <5, 3, -6> rgb 0.5 }
background { rgb <0.1, 0.1, 0.2> }
text { ttf "timrom.ttf" "POV-Ray", 0.3, 0 pigment { rgb <1, 0.7, 0.2> } finish { phong 0.8 } scale 0.8 translate <0, 0, 0> }
plane { y, -0.1 pigment { checker rgb 1 rgb 0.5 } }
