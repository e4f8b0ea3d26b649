// spline_path: spline {} identifiers (linear, quadratic, cubic, natural) evaluated at many points, a spline copied with another type, and a type override in the call.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.9, 0.9, 0.95> }
camera { location <0, 7, -9> look_at <0, 0.5, 0> angle 48 }
light_source { <5, 12, -8> color rgb 1 }
light_source { <-8, 6, -4> color rgb 0.3 shadowless }

plane { y, 0 pigment { rgb <0.7, 0.72, 0.75> } }

#declare Path = spline {
  cubic_spline
  -1, <-4, 0.3, 2>,
   0, <-3, 0.3, 0>,
   1, <-1, 1.5, -1>,
   2, < 1, 0.4, 0>,
   3, < 3, 1.2, 1>,
   4, < 4, 0.3, 3>
}
#declare Lin  = spline { linear_spline 0, <-3, 0.2, -2> 1, <0, 1, -2.5> 2, <3, 0.2, -2> }
#declare Quad = spline { quadratic_spline 0, <-3, 0.2, 2.5>, 1, <-1, 1.4, 2.5>, 2, <1, 0.3, 2.5>, 3, <3, 1.0, 2.5> }
#declare Nat  = spline { Path natural_spline }
#declare Size = spline { natural_spline 0, 0.06, 1, 0.16, 2, 0.08, 3, 0.14 }

#for (I, 0, 60)
  #declare T = I * 0.05;
  sphere { Path(T), 0.12 pigment { rgb <0.9, 0.3, 0.2> } }
  sphere { Nat(T) + <0, 0.9, 0>, 0.09 pigment { rgb <0.2, 0.4, 0.9> } }
  sphere { Quad(T), Size(T).x pigment { rgb <0.2, 0.8, 0.4> } }
#end
#for (I, 0, 20)
  #declare T = I * 0.1;
  sphere { Lin(T), 0.1 pigment { rgb <0.9, 0.8, 0.2> } }
  sphere { Lin(T, cubic_spline) + <0, 0, -0.6>, 0.06 pigment { rgb <0.6, 0.2, 0.8> } }
#end
