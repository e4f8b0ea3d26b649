// fog: a constant fog (rgbf colour) plus a ground fog with fog_offset, fog_alt and a tilted up vector, over a row of spheres on a checker plane running into the distance.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 10> angle 60 }
background { rgb <0.3, 0.4, 0.6> }
light_source { <-10, 20, -10>, rgb 1 }
fog { fog_type 1 distance 80 color rgbf <0.7, 0.7, 0.75, 0.3> }
fog { fog_type 2 distance 8 color rgb <0.9, 0.85, 0.8> fog_offset 0.3 fog_alt 0.4 up <0, 1, 0.1> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
#for (I, 0, 7)
  sphere { <(mod(I, 2) * 2 - 1) * 1.5, 1, I * 4>, 1 pigment { rgb <0.9, 0.4 + I * 0.07, 0.2> } finish { phong 0.4 } }
#end
