// Area light: a 5x5 grid (full subdivision, no adaptive) and a 3x1 line light, soft shadows of a sphere and a box on a plane.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.8, 0> angle 50 }
light_source {
  <-3, 8, -3>, rgb 0.9
  area_light <3, 0, 0>, <0, 0, 3>, 5, 5
}
light_source {
  <4, 5, -6>, rgb <0.3, 0.3, 0.4>
  area_light <2, 0, 0>, <0, 0, 0>, 3, 1
}
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.8, 0, -0.5>, <2.2, 1.6, 0.9> rotate y*20 pigment { rgb <0.3, 0.5, 0.9> } }
