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

#declare Palette = array[4] { Red, Green * 0.8, rgb <0.2, 0.3, 1>, Gold };
#declare R = seed(4711);

// A random field of balls, coloured by a #switch on the ball's index.
#declare I = 0;
#while (I < 30)
  #declare P = <rand(R) * 8 - 4, 0, rand(R) * 6 - 2>;
  #declare Size = 0.15 + 0.25 * rand(R);
  #switch (mod(I, 4))
    #case (0) #declare C = Palette[0]; #break
    #case (1) #declare C = Palette[1]; #break
    #range (2, 2.5) #declare C = Palette[2]; #break
    #else #declare C = Palette[3];
  #end
  sphere { P + y * Size, Size pigment { color C } finish { phong 0.5 } }
  #declare I = I + 1;
#end

// A recursive macro: a tower of shrinking boxes.
#macro Tower(Base, Width, Levels)
  box {