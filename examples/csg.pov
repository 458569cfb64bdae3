// The four CSG operations side by side, made of a box and a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <4, 9, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 0.95 rgb 0.6 } }
#declare B = box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7> pigment { rgb <0.3, 0.55, 1> } }
#declare S = sphere { <0.4, 1.2, -0.4>, 0.75 pigment { rgb <1, 0.5, 0.2> } }
union        { object { B } object { S } translate -4.5*x }
merge        { box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7> } sphere { <0.4, 1.2, -0.4>, 0.75 }
               pigment { rgbf <0.6, 0.9, 0.6, 0.7> } translate -1.5*x }
intersection { object { B } object { S } translate 1.5*x }
difference   { object { B } object { S } translate 4.5*x }
