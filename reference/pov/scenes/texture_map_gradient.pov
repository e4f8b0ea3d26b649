// texture_map: gradient and bozo patterns (with turbulence, frequency, transforms) blending textures that have their own finishes and normals; entries as declared textures and texture bodies; a nested texture_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7.5> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -7> color rgb 1 }
background { rgb <0.35, 0.45, 0.65> }
#declare T_Shiny = texture { pigment { rgb <0.9, 0.2, 0.15> } finish { phong 0.9 phong_size 80 reflection 0.2 } }
#declare T_Matte = texture { pigment { rgb <0.2, 0.7, 0.3> } normal { bumps 0.7 scale 0.15 } finish { diffuse 0.8 } }
plane { y, 0
  texture { gradient x
    texture_map { [0.2 T_Shiny] [0.3 pigment { rgb 0.85 } finish { specular 0.5 }] [0.7 pigment { rgb 0.85 }] [0.8 T_Matte] }
    scale 2.5 }
}
sphere { <-1.6, 1, 0>, 1
  texture { bozo turbulence 0.4 frequency 2
    texture_map { [0 T_Shiny] [0.5 T_Matte] [1 pigment { rgb <0.2, 0.3, 0.9> } normal { dents 1.5 scale 0.2 } finish { phong 0.5 }] }
    scale 0.5 }
}
sphere { <1.6, 1, 0>, 1
  texture { gradient y
    texture_map {
      [0.3 T_Matte]
      [0.7 spherical texture_map { [0 T_Shiny] [1 pigment { rgb <1, 0.9, 0.3> } finish { phong 0.7 }] } scale 0.5]
    }
    translate <0, 0.5, 0> }
}
