// camera_orthographic: an orthographic camera with right/up setting the view size,
// a sky vector tilting the view, and CSG intersection/inverse objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb 0.15 }
camera {
  orthographic
  location <4, 5, -6>
  look_at <0, 0.6, 0>
  right x * 8
  up y * 6
  sky <0.15, 1, 0>
}
light_source { <6, 10, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
intersection {
  box { -1, 1 }
  sphere { 0, 1.35 }
  pigment { rgb <0.2, 0.6, 0.9> }
  finish { phong 0.7 specular 0.3 }
  translate <-1.5, 1, 0>
}
intersection {
  sphere { 0, 1 }
  cylinder { -2 * x, 2 * x, 0.5 inverse }
  pigment { rgb <0.9, 0.4, 0.2> }
  translate <1.5, 1, 0.5>
}
