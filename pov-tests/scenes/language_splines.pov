// Splines of every interpolation type placing spheres, a spline function
// shaping a pigment, and spline calls with a type argument and a member.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -20> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }

#declare Path = spline {
  natural_spline
  -1, <-4, -1, 0>
   0, <-2,  1, 0>
   1, < 0, -1, 0>
   2, < 2,  2, 0>
   4, < 4, -1, 0>
}
#declare I = 0;
#while (I < 4)
  #declare T = -1;
  #while (T <= 4)
    #switch (I)
      #case (0) #declare P = Path(T, linear_spline); #break
      #case (1) #declare P = Path(T, quadratic_spline); #break
      #case (2) #declare P = Path(T, cubic_spline); #break
      #else #declare P = Path(T);
    #end
    sphere { P + <0, 2.2 - I * 1.45, 0>, 0.12
      pigment { rgb <I / 3, 1 - I / 3, 0.5 + Path(T).y / 4> } }
    #declare T = T + 0.125;
  #end
  #declare I = I + 1;
#end

#declare Ramp = function { spline { cubic_spline 0, <0, 0, 0> 0.3, <0.8, 0.2, 0> 0.7, <0.2, 0.9, 0> 1, <1, 1, 0> } }
plane { z, 1
  pigment { function { Ramp(x - floor(x)).y } color_map { [0 rgb <0.2, 0, 0.3>] [1 rgb <1, 0.9, 0.6>] } scale 3 }
  finish { ambient 0.3 }
}
