// shapes_inc_transforms: objects from shapes.inc (Round_Box, Wire_Box,
// Supertorus-free rounded shapes), macros from transforms.inc (Reorient_Trans,
// Axis_Rotate_Trans, Center_Trans-free), math.inc functions, and vaxis_rotate/vrotate.
#version 3.7;
#include "colors.inc"
#include "math.inc"
#include "transforms.inc"
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.6, 0> angle 50 }
light_source { <5, 9, -6> color White }
light_source { <-6, 5, -4> color Gray40 }
background { rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { checker color Gray80 color Gray50 } }

object { Round_Box(<-1, 0, -1>, <1, 1.4, 1>, 0.25, no) pigment { color Orange } translate x * -3 }
object { Wire_Box(<-0.9, 0, -0.9>, <0.9, 1.8, 0.9>, 0.08, no) pigment { color SkyBlue } }
cylinder { 0, y * 2, 0.25 pigment { color Coral }
           transform { Reorient_Trans(y, <1, 1, 0>) } translate <2.6, 0.2, 0> }
#declare Ring = torus { 0.6, 0.12 pigment { color Gold } finish { phong 0.7 } }
#for (I, 0, 4)
  object { Ring transform { Axis_Rotate_Trans(<1, 1, 0>, I * 36) }
           translate vaxis_rotate(<1, 0, 0>, y, I * 72) * 1.5 + <0, 1 + even(I) * 0.4, 2.5> }
#end
sphere { vrotate(<2.5, 0.5, 0>, <0, degrees(pi / 3), 0>), 0.5 + sind(30) * 0.2 pigment { color Violet } }
