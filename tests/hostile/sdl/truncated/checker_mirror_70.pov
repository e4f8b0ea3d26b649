// checker_mirror: a checkered floor in a narrow corridor of two facing mirror
// walls, with two coloured spheres and a mirror ball. Rays down the corridor
// bounce between the walls, so each extra trace level lights up a further
// stretch of it. Render with `Declare=Depth=N` (N = 1..6) to pick
// max_trace_level; without it the depth is POV-Ray's default, 5.
#version 3.7;
#ifndef (Depth)
  #declare Depth = 5;
#end
global_settings { assumed_gamma 1.0 max_trace_level Depth adc_bailout 1/255 }
background { rgb <0.3, 0.45, 0.8> }

camera {
  location <0.4, 1.3, -4>
  right x*4/3
  up y
  look_at <-0.2, 0.9, 6>
  angle 64
}

light_source { <0.5, 8, -3> color rgb <1, 1, 1> }

// Checker floor; the squares are 0.8 units, offset so the floor (y = 0) lies
// mid-square in y.
plane {
  y, 0
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.15, 0.15, 0.2> translate <0, 0.5, 0> scale 0.8 }
  finish { ambient 0.1 diffuse 0.7 }
}

// Two facing mirror walls, 3.2 units apart and 2.4 high, slightly tinted.
box {
  <-1.8, 0, -6>, <-1.6, 2.4, 30>
  pigment { rgb <0.2, 0.25, 0.2> }
  finish { ambient 0.05 diffuse 0.1 reflection rgb <0.85, 0.9, 0.85> }
}
box {
  <1.6, 0, -6>, <1.8, 2.4, 30>
  pigment { rgb <0.25, 0.2,