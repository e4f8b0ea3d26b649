// sky_sphere under #version 3.6 (with assumed_gamma 1.0): POV-Ray 3.6's layer rule, where filter and transmit of the layers above multiply, over a background; a translated sky and a declared sky_sphere.
#version 3.6;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 2, 0> angle 75 }
background { rgb <0.6, 0.1, 0.1> }
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.8, 0.7, 0.5>] [1 rgb <0.1, 0.2, 0.6>] } }
  pigment { gradient x color_map { [0 rgbft <1, 1, 1, 0.3, 0.5>] [0.5 rgbf <0.2, 0.9, 0.3, 0.8>] [1 rgbt <0.5, 0.5, 1, 0.9>] } scale 0.7 }
  pigment { gradient z color_map { [0 rgbt <1, 0.8, 0.8, 1>] [1 rgbf <1, 1, 0, 0.5>] } }
}
sky_sphere { Sky translate <0, -0.3, 0> emission 0.9 }
plane { y, 0 pigment { checker rgb 0.7 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.8 } finish { reflection 0.6 } }
light_source { <3, 8, -4>, rgb 1 }
