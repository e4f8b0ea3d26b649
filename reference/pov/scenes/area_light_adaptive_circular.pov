// Area lights: adaptive 1 with circular and orient on a 9x9 grid, and an adaptive 0 area spotlight (9x5), over a checker plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 45 }
light_source {
  <2, 7, -4>, rgb 0.8
  area_light <2.5, 0, 0>, <0, 2.5, 0>, 9, 9
  adaptive 1
  circular
  orient
}
light_source {
  <-5, 6, 2>, rgb <0.6, 0.5, 0.4>
  spotlight point_at <-0.5, 0, 0> radius 20 falloff 35 tightness 5
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 9, 5
  adaptive 0
}
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 scale 1.5 } }
sphere { <-0.8, 1, 0.3>, 1 pigment { rgb <0.4, 0.8, 0.4> } }
cylinder { <1.6, 0, -0.8>, <1.6, 2.2, -0.8>, 0.4 pigment { rgb <0.9, 0.8, 0.3> } }
