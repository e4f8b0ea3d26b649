// Stability suite, coincident surfaces (issue 6): the test
// (tests/stability/test_stability_coincident.cpp) declares CASE first.
// 1: two coincident planes, red declared first, blue second;
// 2: two boxes sharing their top face, red first, blue second;
// 3: difference of a box and a box sharing its top and bottom faces (a hole);
// 4: intersection of two boxes sharing three faces;
// 5: merge of a box and a smaller box sharing its top face.
// Flat colours (ambient 1, diffuse 0): each surface is one colour, so any
// pixel unlike its neighbours is speckle.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb 0 }
camera { location <0.6, 3, -4> look_at <0, 0.3, 0> angle 50 }
#declare Red = texture { pigment { color rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
#declare Blue = texture { pigment { color rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } }
#declare Green = texture { pigment { color rgb <0, 1, 0> } finish { ambient 1 diffuse 0 } }
#switch (CASE)
  #case (1)
    plane { y, 0 texture { Red } }
    plane { y, 0 texture { Blue } }
  #break
  #case (2)
    box { <-1.5, 0, -1.5>, <1.5, 1, 1.5> texture { Red } }
    box { <-1, 0.5, -1>, <1, 1, 1> texture { Blue } }
  #break
  #case (3)
    plane { y, -0.01 texture { Green } }
    difference {
      box { <-1.5, 0, -1.5>, <1.5, 1, 1.5> texture { Red } }
      box { <-0.7, 0, -0.7>, <0.7, 1, 0.7> texture { Blue } }
    }
  #break
  #case (4)
    intersection {
      box { <-1.5, 0, -1.5>, <1.5, 1, 1.5> texture { Red } }
      box { <-1.5, 0, -1.5>, <0.5, 1, 0.5> texture { Blue } }
    }
  #break
  #case (5)
    merge {
      box { <-1.5, 0, -1.5>, <1.5, 1, 1.5> texture { Red } }
      box { <-0.7, 0.2, -0.7>, <0.7, 1, 0.7> texture { Blue } }
    }
  #break
#end
