// Radiosity: rad_def.inc's Rad_Settings(Radiosity_IndoorHQ) with brightness on top; a mirror and phong stay Whitted; ambient ignored.
#version 3.7;
#include "rad_def.inc"
global_settings {
  assumed_gamma 1.0
  radiosity {
    Rad_Settings(Radiosity_IndoorHQ, off, off)
    count 1200
    error_bound 0.12
    brightness 1.4
  }
}

camera { location <0.3, 1.3, -3.5> look_at <0, 0.7, 0> angle 48 }
light_source { <1.5, 3, -2> color rgb 0.8 }
background { rgb <0.1, 0.12, 0.2> }

plane { y, 0 pigment { checker rgb 0.8 rgb <0.5, 0.6, 0.8> scale 0.5 } finish { ambient 0.4 diffuse 0.7 } }
box { <-2, 0, 1.2>, <2, 2.5, 1.3> pigment { rgb <0.8, 0.4, 0.3> } finish { ambient 0.4 diffuse 0.7 } }
sphere { <-0.7, 0.55, 0>, 0.55 pigment { rgb 0.9 } finish { ambient 0.5 diffuse 0.6 phong 0.6 phong_size 40 } }
sphere { <0.7, 0.55, 0.2>, 0.55 pigment { rgb 0.1 } finish { ambient 0 diffuse 0.1 reflection 0.75 } }
