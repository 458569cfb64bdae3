// clipped_by: open cut surfaces (inside visible), a clipped child in a difference, clipped CSG, transforms after the clip.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { 0, 1 clipped_by { plane { -z, 0.2 } } translate <-2.2, 1, 0>
  pigment { rgb <1, 0.5, 0.2> } interior_texture { pigment { rgb <0.2, 0.8, 0.3> } } }
difference { box { -0.8, 0.8 } sphere { 0, 1.1 clipped_by { plane { y, 0 } } } translate <0, 0.8, 0.5> pigment { rgb <0.3, 0.6, 1> } }
union { sphere { <-0.3, 0, 0>, 0.6 } sphere { <0.3, 0, 0>, 0.6 } clipped_by { box { -1, <1, 0.3, 1> } } clipped_by { plane { x, 0.5 } }
  rotate 30*y translate <2.2, 0.7, 0> pigment { rgb <1, 1, 0.3> } }
