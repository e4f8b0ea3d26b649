// quadric_shapes: the general quadric - shapes_old.inc's quadric objects
// (Ellipsoid, Cylinder_Y, QCone_Y, Paraboloid_Y, Hyperboloid_Y) clipped to
// boxes by intersection, and a saddle written with mixed terms.
#version 3.7;
#include "colors.inc"
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <5, 9, -7> color White }
light_source { <-6, 6, -3> color Gray40 }
background { rgb <0.45, 0.55, 0.7> }
plane { y, 0 pigment { checker color Gray80 color Gray45 } }

#declare Clip = box { <-1, -1, -1>, <1, 1, 1> }
intersection { object { Cylinder_Y scale 0.6 } object { Clip }
  pigment { color Orange } finish { phong 0.5 } translate <-3, 1, 0> }
intersection { object { QCone_Y scale <0.6, 1, 0.6> } object { Clip }
  pigment { color SkyBlue } finish { phong 0.5 } translate <-1, 1, 0> }
intersection { object { Paraboloid_Y scale <0.5, 1, 0.5> } object { Clip }
  pigment { color YellowGreen } finish { phong 0.5 } translate <1, 1, 0> }
intersection { object { Hyperboloid_Y scale <0.4, 0.6, 0.4> } object { Clip }
  pigment { color Coral } finish { phong 0.5 } translate <3, 1, 0> }
object { Ellipsoid scale <1.2, 0.5, 0.7> pigment { color Violet } finish { phong 0.6 }
  translate <-1.5, 0.5, 2.5> }
intersection {
  quadric { <0, 0, 0>, <1, 0, 0>, <0, -1, 0>, 0 }  // y = x z
  box { <-1.2, -1.2, -1.2>, <1.2, 1.2, 1.2> }
  pigment { color Gold } finish { phong 0.4 }
  rotate y * 20 translate <1.8, 1.3, 2.8>
}
