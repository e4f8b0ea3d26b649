// Normals from pattern slopes: granite, agate, bozo, marble, gradient with slope_map and accuracy, a normal_map of bumps/dents blended by a gradient, and checker with listed normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -8> look_at <0, 0.6, 0.5> angle 50 }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <7, 5, -4> color rgb 0.35 }
plane { y, 0
  pigment { rgb 0.7 }
  normal { checker normal { bumps 0.8 scale 0.1 } normal { gradient x 0.6 scale 0.3 } scale 1.5 }
  finish { specular 0.3 }
}
#declare Fin = finish { phong 0.7 phong_size 50 }
sphere { <-2.6, 1, 0>, 0.9 pigment { rgb <0.8, 0.7, 0.6> } normal { granite 0.4 scale 0.8 } finish { Fin } }
sphere { <-0.9, 1, 0>, 0.9 pigment { rgb <0.6, 0.7, 0.9> } normal { agate 0.5 agate_turb 0.8 scale 0.7 } finish { Fin } }
sphere { <0.9, 1, 0>, 0.9 pigment { rgb <0.9, 0.6, 0.6> } normal { bozo 1.0 scale 0.3 accuracy 0.01 } finish { Fin } }
sphere { <2.6, 1, 0>, 0.9 pigment { rgb <0.7, 0.9, 0.6> } normal { marble 0.8 turbulence 0.6 scale 0.5 } finish { Fin } }
box { <-3.4, 0, -2.6>, <-0.2, 0.3, -1.6>
  pigment { rgb <0.85, 0.8, 0.5> }
  normal { gradient x 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.4 }
  finish { Fin }
}
box { <0.2, 0, -2.6>, <3.4, 0.3, -1.6>
  pigment { rgb <0.55, 0.75, 0.85> }
  normal { gradient x normal_map { [0.3 bumps 0.8 scale 0.1] [0.7 dents 2 scale 0.2] } scale 1.2 }
  finish { Fin }
}
