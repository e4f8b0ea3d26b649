// Legacy gamma: assumed_gamma 2.2 (colour literals are working values, output is decoded with 2.2 and sRGB-encoded) under #version 3.7; diffuse, phong, reflection and a gradient.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 8, -5>, rgb 1 }
light_source { <5, 3, -3>, rgb <0.3, 0.3, 0.5> }
background { rgb <0.3, 0.5, 0.7> }
plane { y, 0 pigment { gradient x color_map { [0 rgb <0.9, 0.9, 0.8>] [1 rgb <0.2, 0.3, 0.2>] } scale 4 } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.8 phong_size 30 } }
sphere { <1.2, 1, 0.5>, 1 pigment { rgb 0.7 } finish { reflection 0.5 diffuse 0.3 } }
