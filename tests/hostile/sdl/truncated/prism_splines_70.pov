// prism_splines: prism with linear, quadratic, cubic and bezier splines, linear and conic sweeps, open, a hole sub-shape, sturm
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.3, 0> }
light_source { <-6, 12, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.8 } }
// Linear spline with a square hole (two closed sub-shapes).
prism { linear_spline linear_sweep -1, 0.2, 10,
  <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>,
  <-0.4,-0.4>, <0.4,-0.4>, <0.4,0.4>, <-0.4,0.4>, <-0.4,-0.4>
  pigment { rgb <1, 0.6, 0.2> } finish { phong 0.4 } rotate y*20 translate <-2.6, 0, 1> }
// Quadratic spline: first point is a control point, closes on the second.
prism { quadratic_spline 0, 1, 7,
  <0.8, 0>, <1, 0.5>, <0, 1>, <-1, 0.3>, <-0.5, -0.9>, <0.8, -0.6>, <1, 0.5>
  pigment { rgb <0.3, 0.7, 1> } finish { specular 0.5 } translate <0, -1, 1.5> }
// Cubic spline, open (no caps), sturm.
prism { cubic_spline -1, 0.6, 8,
  <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>
  open sturm
  pigment { rgb <0.4, 1, 0.4> } finish { phong 0.3 } scale <0.9, 1, 0.6> translate <2.