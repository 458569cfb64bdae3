// pigment_map entries are evaluated at the outer pattern's point: object transforms are not applied to them twice.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at 0 angle 40 }
light_source { <0, 0, -100> rgb 1 }
box { <-2, -2, 0>, <2, 2, 1>
  pigment { gradient x pigment_map { [0 radial frequency 10 rotate x*90] [1 checker rgb 1 rgb 0 scale 0.5] } turbulence 0.2 }
  translate -2*x rotate 10*z }
box { <-2, -2, 0>, <2, 2, 1> pigment { radial frequency 10 rotate x*90 } translate 2*x }
