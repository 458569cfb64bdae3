// text { ttf … }: csg internal (matched against POV-Ray by the text helper's checks).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 10, -10> rgb 1 }
background { rgb 0.2 }
text { ttf "cyrvetic" "Wave & 8", 1, <0.02, 0.05, 0> pigment { rgb <0.3, 0.8, 1> } rotate <0, -30, 0> translate <-2, 0, 0> }
difference {
  text { internal 3 "Ab@", 0.5, 0 pigment { rgb <1,0.3,0.3> } scale 1.2 translate <-1.5, -1.2, -0.5> }
  sphere { <-0.5, -0.8, -0.5>, 0.45 pigment { rgb 1 } }
}
