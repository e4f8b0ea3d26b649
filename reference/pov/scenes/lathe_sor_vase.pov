// lathe_sor_vase: lathe with linear, quadratic, cubic and bezier splines, sor closed and open, transformed
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -10> look_at <0, 0.8, 0> }
light_source { <-6, 12, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 pigment { checker rgb 0.25 rgb 0.8 } }
// Linear lathe: a spinning-top outline.
lathe { linear_spline 5, <0, 0>, <0.8, 0.5>, <0.5, 1.2>, <0.2, 1.8>, <0, 1.9>
  pigment { rgb <1, 0.6, 0.2> } finish { phong 0.4 } translate <-3.3, 0, 0> }
// Quadratic lathe (first point a control point).
lathe { quadratic_spline 6, <0, -0.5>, <0.4, 0>, <0.9, 0.6>, <0.3, 1.4>, <0.6, 2>, <0.9, 2.6>
  pigment { rgb <0.3, 0.7, 1> } finish { specular 0.5 } translate <-1.6, 0, 0.5> }
// Cubic lathe, a closed vase profile (inside and outside wall).
lathe { cubic_spline 9,
  <0.5, -0.2>, <0.0, 0.0>, <0.8, 0.4>, <0.9, 1.2>, <0.4, 2.0>, <0.35, 1.95>, <0.8, 1.2>, <0.0, 0.1>, <0.5, 0.4>
  pigment { rgb <0.4, 1, 0.4> } finish { phong 0.3 } translate <0, 0, 0> }
// Bezier lathe: one closed egg-like outline of two pieces.
lathe { bezier_spline 8,
  <0, 0>, <1.2, 0>, <0.6, 1.8>, <0, 1.8>,
  <0, 1.8>, <0, 1.2>, <0, 0.6>, <0, 0>
  pigment { rgb <0.9, 0.3, 0.6> } finish { phong 0.5 } translate <1.6, 0, 0.5> }
// Sor, closed (with caps) and an open one tilted to show inside.
sor { 7, <0, -0.2>, <0.6, 0>, <0.4, 0.5>, <0.8, 1.1>, <0.5, 1.6>, <0.6, 2>, <0.5, 2.2>
  pigment { rgb <1, 1, 0.3> } finish { phong 0.4 } translate <3.3, 0, 0> }
sor { 6, <0, 0>, <0.5, 0>, <0.3, 0.4>, <0.6, 0.8>, <0.7, 1.2>, <0.7, 1.4>
  open pigment { rgb <0.7, 0.5, 1> } rotate x*-35 translate <-0.3, 0.4, -2.5> }
