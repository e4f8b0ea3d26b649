// colour_forms_defaults: colour forms (rgb, rgbf, rgbt, rgbft, srgb, srgbt,
// color red/green/blue, colour identifiers and arithmetic), #default, and declared
// cameras, lights, transforms, finishes and interiors used by name.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.9, 0.95, 1> }
#default { finish { ambient 0.15 diffuse 0.7 phong 0.3 } }
#declare Cam = camera { location <0, 2.5, -7> look_at <0, 0.7, 0> angle 52 }
camera { Cam }
#declare Key = light_source { <4, 8, -5> color rgb 1 }
light_source { Key }
light_source { Key translate x * -10 }
background { srgb <0.55, 0.6, 0.7> }
plane { y, 0 pigment { color red 0.6 green 0.6 blue 0.5 } }

#declare Lift = transform { rotate y * 20 translate y * 0.7 }
#declare Orange = color rgb <1, 0.5, 0.1>;
#declare Shiny = finish { phong 0.9 phong_size 90 reflection 0.15 }
#declare Glass = interior { ior 1.45 }

sphere { <-3, 0, 0>, 0.7 pigment { Orange * 0.8 + <0, 0.1, 0.3> } transform { Lift } }
box { -0.6, 0.6 pigment { srgb <0.2, 0.7, 0.4> } finish { Shiny } transform { Lift } translate x * -1.5 }
sphere { <0, 0.7, 0>, 0.7 pigment { rgbf <0.6, 0.8, 1, 0.8> } finish { Shiny } interior { Glass } }
sphere { <1.5, 0.7, 0>, 0.7 pigment { rgbt <1, 0.3, 0.3, 0.6> } }
sphere { <3, 0.7, 0>, 0.7 pigment { rgbft <0.9, 0.9, 0.2, 0.4, 0.3> } interior { Glass } }
cylinder { <-3, 0, 2>, <3, 0, 2>, 0.3 pigment { srgbt <0.8, 0.2, 0.9, 0.3> } }
