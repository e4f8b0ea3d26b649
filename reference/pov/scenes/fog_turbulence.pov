// fog: constant fog with turbulence, octaves, omega, lambda and turb_depth, and a ground fog with turbulence; POV-Ray's noise decides the streaks.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 5> angle 60 }
background { rgb <0.1, 0.2, 0.4> }
light_source { <5, 15, -10>, rgb 1 }
fog { distance 30 color rgb <0.8, 0.8, 0.9> turbulence <0.4, 0.8, 0.4> octaves 4 omega 0.6 lambda 2.2 turb_depth 0.4 }
fog { fog_type 2 distance 5 color rgbt <0.7, 0.9, 0.7, 0.2> fog_offset 0 fog_alt 0.5 turbulence 1.5 turb_depth 0.8 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
box { <-3, 0, 4>, <-1, 3, 6> pigment { rgb <0.8, 0.3, 0.3> } }
sphere { <1.5, 1, 3>, 1 pigment { rgb <0.3, 0.8, 0.3> } }
