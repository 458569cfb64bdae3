// blob: spheres, a cylinder component, a negative component, element transforms, sturm, in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
blob { threshold 0.6
  sphere { <-0.5, 0, 0>, 1, 1 } sphere { <0.5, 0, 0>, 1, 1 } sphere { <0, 0.7, 0>, 0.8, strength -0.5 }
  translate <-2.2, 1, 0> pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
blob { threshold 0.5
  cylinder { <-0.8, 0, 0>, <0.8, 0, 0>, 0.5, 1 } sphere { 0, 0.7, 1 scale <1, 2, 1> } component 1, 0.6, <0, 0, -0.5>
  sturm rotate 30*y translate <0.3, 1, 0> pigment { rgb <0.3, 0.6, 1> } }
difference { blob { threshold 0.5 sphere { 0, 1.2, 1 } sphere { <0, 0.8, 0>, 0.8, 1 } } box { <-1, 0.5, -1>, <0, 2, 0> }
  translate <2.4, 0.8, 0> pigment { rgb <0.4, 1, 0.4> } }
