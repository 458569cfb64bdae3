// Bounds of clipped objects and of intersections as POV-Ray computes them: the clip box replaces an object's box only when smaller, height fields are left out of intersection boxes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -7> look_at <0, 0.2, 0> angle 48 }
light_source { <6, 12, -8> rgb 1 }
background { rgb <0.25, 0.3, 0.4> }
#declare HF = height_field { png "plasma2.png" translate <-0.5, 0, -0.5> scale <2.4, 1, 2.4> }
// A long cylinder clipped by the same field keeps its own box check, drawn below the field too.
cylinder { -4*y, 4*y, 0.7 clipped_by { object { HF } } pigment { rgb <0.3, 0.7, 0.9> } translate <0, 0, 0> }
// An intersection of a box and a height field: the box face below the field is inside it.
intersection { object { HF } box { <-0.8, -1, -0.8>, <0.8, 2, 0.8> } pigment { rgb <0.5, 0.9, 0.4> } translate <2.2, 0, 0> }
