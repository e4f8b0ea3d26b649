// include_materials: textures from the standard include files - metals.inc,
// golds.inc, glass.inc, finish.inc, colors.inc and woods.inc - on a row of objects.
// suite: aa
#version 3.7;
#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
#include "woods.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 }
background { rgb <0.4, 0.5, 0.7> }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 48 }
light_source { <4, 9, -8> color White }
light_source { <-6, 5, -3> color rgb 0.4 }

plane { y, 0 pigment { checker color Gray60 color Gray30 } finish { Dull } }

sphere { <-3, 0.8, 0>, 0.8 texture { T_Chrome_3C } }
sphere { <-1, 0.8, 0>, 0.8 texture { T_Gold_4B } }
sphere { <1, 0.8, 0>, 0.8 texture { T_Brass_2A } }
sphere { <3, 0.8, 0>, 0.8 texture { T_Glass3 } interior { I_Glass1 } }
box { <-1, 0, -1>, <1, 0.6, 1> rotate y * 30 translate <-1.5, 0, 2.5>
      pigment { P_WoodGrain1A scale 0.3 } finish { Shiny } }
cylinder { <0, 0, 0>, <0, 1.6, 0>, 0.5 translate <1.8, 0, 2.8>
           pigment { P_WoodGrain5A rotate x * 90 scale 0.4 } finish { Phong_Glossy } }
