// Block-pattern textures: checker, hexagon and brick patterns of whole textures (finishes, normals, a nested checker, a transparent entry), scaled and rotated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7.5> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <5, 6, -6> color rgb 0.3 }
background { rgb <0.3, 0.35, 0.5> }
plane { y, 0
  texture { checker
    texture { pigment { rgb 0.9 } finish { reflection 0.3 specular 0.6 } }
    texture { pigment { rgb <0.2, 0.25, 0.5> } normal { bumps 0.5 scale 0.15 } }
    rotate y * 20 }
}
sphere { <-2.2, 1, 0>, 1
  texture { hexagon
    texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 } }
    texture { pigment { rgb <0.9, 0.85, 0.3> } normal { dents 1.2 scale 0.2 } }
    texture { checker texture { pigment { rgb 0.1 } } texture { pigment { rgb 1 } } scale 0.5 }
    scale 0.25 rotate x * 90 }
}
box { <-0.93, 0, -0.93>, <0.93, 1.8, 0.93>
  texture { brick
    texture { pigment { rgb 0.6 } normal { granite 0.3 scale 0.4 } }
    texture { pigment { rgb <0.7, 0.25, 0.15> } finish { specular 0.3 } }
    scale 0.12 }
  rotate y * 30
}
sphere { <2.2, 1, 0>, 1
  texture { checker
    texture { pigment { rgbt <0.3, 0.8, 0.4, 0.6> } finish { phong 0.9 } }
    texture { pigment { rgb <0.3, 0.2, 0.7> } finish { phong 0.4 } }
    scale 0.5 }
}
