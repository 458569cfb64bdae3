// trace(), inside(), min_extent() and max_extent() at parse time: spheres dropped onto a surface, a box around an object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <4, 8, -5> rgb 1 }
#declare Ground = union { plane { y, 0 } sphere { <0, -2, 0>, 2.8 } }
object { Ground pigment { checker rgb 0.9 rgb 0.5 } }
#declare N = <0, 0, 0>;
#declare I = 0;
#while (I < 9)
  #declare X = -3 + I * 0.75;
  #declare P = trace(Ground, <X, 10, 0>, -y, N);
  sphere { P + N * 0.2, 0.2 pigment { rgb <1, 0.5 + N.x / 2, 0.2> } }
  #declare I = I + 1;
#end
#declare T = torus { 0.8, 0.2 rotate <30, 0, 20> translate <0, 1.5, 1.5> }
object { T pigment { rgb <0.2, 0.6, 1> } }
#declare Lo = min_extent(T);
#declare Hi = max_extent(T);
box { Lo, Hi pigment { rgbt <1, 1, 1, 0.8> } }
#if (inside(Ground, <0, 0.5, 0>) & !inside(Ground, <2.5, 0.5, 0>))
  sphere { <2.5, 1.8, 0>, 0.3 pigment { rgb <0.4, 1, 0.4> } }
#end
