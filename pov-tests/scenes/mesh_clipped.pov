// A clipped mesh: the clipping plane removes the nearer of two parallel
// triangles, so the one behind must show (a mesh's tree walk may only stop
// at its nearest hit when nothing can clip that hit away).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
light_source { <-10, 20, -15> rgb 1 }
mesh { triangle { <-2,-2,0>, <2,-2,0>, <0,2,0> } triangle { <-2,-2,1>, <2,-2,1>, <0,2,1> }
  clipped_by { plane { z, 0.5 inverse } } pigment { rgb <1,0.5,0.2> } }
mesh { triangle { <-2,-2,0>, <2,-2,0>, <0,2,0> } triangle { <-2,-2,1>, <2,-2,1>, <0,2,1> } pigment { rgb <0.2,0.5,1> } translate <3,0,0> }
