// material_map: textures chosen by the palette index of povmap.png (from
// the standard include folder; it uses indices 0 to 3, and index 3 takes
// the last of the 3 textures). One planar map repeats, one is a `once`
// spherical map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at 0 angle 45 }
light_source { <-10, 10, -20> rgb 1 }
background { rgb 0.1 }
#declare Materials = texture {
  material_map {
    png "povmap.png"
    texture { pigment { rgb <0.2, 0.2, 0.9> } finish { specular 0.5 } }
    texture { pigment { checker rgb 1 rgb 0.5 scale 0.05 } }
    texture { pigment { rgb <1, 0.6, 0.1> } finish { ambient 0.4 } }
  }
}
box { <-1, -1, 0>, <1, 1, 0.1>
  texture { Materials scale 2 translate <-1, -1, 0> }
  scale <1.33, 1, 1> translate <-1.8, 0, 0>
}
sphere { 0, 1.4
  texture {
    material_map { png "povmap.png" once map_type 1
      texture { pigment { rgb <0.9, 0.1, 0.1> } }
      texture { pigment { rgb <0.1, 0.9, 0.3> } }
      texture { pigment { rgb 1 } finish { reflection 0.3 } }
    }
    rotate 30 * y
  }
  translate <2, 0, 0>
}
