// mesh_camera distribution 0 with two rays per pixel: two meshes of one
// face per pixel, shifted by half a pixel, whose faces look out along
// slightly fanned normals; location z lifts the origins off the faces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare W = image_width;
#declare H = image_height;
#declare Faces = mesh {
  #local R = 0;
  #while (R < H)
    #local C = 0;
    #while (C < W)
      #local P = <C / W - 0.5, 0.5 - R / H, 0> * <1.33, 1, 1>;
      #local Tilt = <P.x, P.y, 0> * 0.8;
      // The face normal (P1-P2)x(P3-P2) points towards +z, tilted by Tilt.
      triangle { P, P + <0.001, 0, -Tilt.x * 0.001>, P + <0, -0.001, Tilt.y * 0.001> }
      #local C = C + 1;
    #end
    #local R = R + 1;
  #end
}
camera {
  mesh_camera {
    2 0
    mesh { Faces translate <0, 0, -5> }
    mesh { Faces translate <0.004, 0.004, -5> }
  }
  location <0, 0, 0.1>
}
light_source { <-10, 20, -30> rgb 1 }
sphere { <0, 0, 3>, 1.5 pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.4, 1> scale 0.5 } finish { phong 0.6 } }
plane { y, -1.5 pigment { checker rgb 1 rgb 0.3 } }
background { rgb <0.3, 0.5, 0.7> }
