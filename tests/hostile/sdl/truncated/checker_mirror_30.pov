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
background { rgb <0.3,