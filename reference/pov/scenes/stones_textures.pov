// Textures from stones.inc and textures.inc: layered granite/marble stone textures (T_Stone7, T_Stone26, T_Stone44 with its normal, T_Stone10) and textures.inc layered woods and Rusty_Iron.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
camera { location <0, 3.2, -7.5> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.3 }
background { rgb <0.3, 0.35, 0.5> }
plane { y, 0 texture { T_Stone7 scale 2 } }
sphere { <-2.4, 1, 0>, 0.9 texture { T_Stone26 } }
sphere { <-0.8, 1, 0>, 0.9 texture { T_Stone44 } }
sphere { <0.8, 1, 0>, 0.9 texture { T_Stone10 } }
sphere { <2.4, 1, 0>, 0.9 texture { Yellow_Pine scale 0.5 } }
box { <-3, 0, -2.3>, <-0.3, 0.5, -1.5> texture { Rosewood } }
box { <0.3, 0, -2.3>, <3, 0.5, -1.5> texture { Rusty_Iron } }
