// Area lights: a parallel area light (each grid point sends light along itself - point_at), and area_illumination on a wide 5x3 light close to the objects (each grid point lights from its own direction, with fade).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.8, 0> angle 50 }
light_source {
  <-6, 10, -2>, rgb 0.5
  parallel point_at <0, 0, 0>
  area_light <2, 0, 0>, <0, 0, 2>, 4, 4
}
light_source {
  <2, 2.5, -1>, rgb <1, 0.9, 0.7>
  area_light <4, 0, 0>, <0, 0, 2>, 5, 3
  area_illumination
  fade_distance 3 fade_power 2
}
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <-1, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 } }
box { <0.8, 0, -0.5>, <2.2, 1.2, 0.9> rotate y*20 pigment { rgb <0.3, 0.5, 0.9> } }
