// Light groups: a red light that reaches only its group's sphere (global
// lights off), a group that also sees the global light, a nested group
// (POV-Ray 3.7 lights its objects by the inner group's lights only, and the
// outer group's global_lights decides), and light groups inside a
// difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -9> look_at <0, 0.5, 0> angle 55 }
light_source { <-20, 30, -25> rgb 0.8 }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.5 } }

light_group {
  light_source { <5, 5, -5> rgb <1, 0.2, 0.1> }
  sphere { <-3, 0, 0>, 1 pigment { rgb 1 } finish { phong 0.5 } }
  global_lights off
}

light_group {
  light_source { <0, 5, -5> rgb <0.1, 0.3, 1> }
  sphere { <0, 0, 0>, 1 pigment { rgb 1 } }
  light_group {
    light_source { <-5, 4, -5> rgb <0.2, 1, 0.2> }
    sphere { <0, 2.1, 0>, 0.8 pigment { rgb 1 } }
    global_lights off
  }
  global_lights on
}

difference {
  light_group {
    sphere { 0, 1 pigment { rgb 1 } }
    light_source { <-100, 0, -100> rgb <1, 0, 0> }
    global_lights off
  }
  light_group {
    sphere { <0, 1, 0>, 1 pigment { rgb 1 } }
    light_source { <100, 100, 0> rgb <0, 0, 1> }
    global_lights off
  }
  rotate <-45, 0, 0>
  translate <3, 0, 0>
}
