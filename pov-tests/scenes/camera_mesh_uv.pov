// mesh_camera distribution 3 (by uv coordinates): a mesh2 whose uv map
// covers most of the image with two triangles; the camera looks out of a
// bent quad, reversed by a negative direction z. Pixels outside the uv
// triangles get no ray. (POV-Ray 3.7 does not take a mesh2 block inside
// mesh_camera, so the mesh2 is declared and wrapped in a mesh.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Quad = mesh2 {
  vertex_vectors { 4, <-2, -1.5, 0>, <2, -1.5, 1>, <2, 1.5, 0>, <-2, 1.5, 1> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 0.9> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 3> }
}
camera {
  mesh_camera { 1 3 mesh { Quad translate <0, 0, -1> } }
  direction <0, 0, -1>
  location <0, 0, -0.5>
}
light_source { <-10, 20, -30> rgb 1 }
sphere { <0, 0, -6>, 2 pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.4, 1> scale 0.5 } finish { phong 0.6 } }
plane { y, -2 pigment { checker rgb 1 rgb 0.3 } }
background { rgb <0.3, 0.5, 0.7> }
