// lang_macros_rand: the language - a recursive macro, #while and #for loops, arrays,
// #switch, string functions and rand/seed placing spheres where POV-Ray puts them.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
background { rgb <0.6, 0.7, 0.9> }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 45 }
light_source { <5, 10, -6> color rgb 1 }
light_source { <-6, 6, -2> color rgb 0.3 shadowless }

plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }

#declare Palette = array[4] {