// sky_sphere: two pigment layers (a gradient, and a gradient of filter/transmit colours) over a background colour, with a rotation and emission; seen directly and in a mirror sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1.5, 0> angle 70 }
background { rgb <0.2, 0.05, 0.0> }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [0.5 rgb <0.2, 0.4, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } }
  pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.5, 0.5, 0.6>] [1 rgbt <0, 0, 0, 1>] } scale 2 translate -x }
  rotate z*15
  emission rgb <1, 0.95, 0.9>
}
light_source { <5, 10, -5>, rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb 0.9 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
plane { y, -0.2 pigment { checker rgb 0.6 rgb 0.3 } }
