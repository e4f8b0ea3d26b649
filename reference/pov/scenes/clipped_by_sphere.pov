// clipped_by_sphere: clipped_by with a sphere, a plane and an inverse object, clipped_by { bounded_by }, transforms after clipped_by moving the clip, a clipped object in a CSG difference
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.7, 0> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <5, 5, -6> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.8 } }
// A box cut by a sphere: only the box faces inside the sphere remain (open shell).
box { -1, 1 clipped_by { sphere { 0, 1.3 } }
  pigment { rgb <1, 0.6, 0.2> } finish { phong 0.4 } rotate y*30 translate <-2.4, 0.1, 0> }
// A sphere cut by a plane, then the whole thing rotated (the clip turns with it).
sphere { 0, 1 clipped_by { plane { y, 0.3 } }
  pigment { rgb <0.3, 0.7, 1> } finish { specular 0.5 } rotate x*-40 translate <0, 0.2, 0> }
// clipped_by { bounded_by }: a cylinder kept inside its bounding box.
cylinder { <0, -0.9, 0>, <0, 1.5, 0>, 1
  bounded_by { box { <-0.8, -1.1, -1.2>, <0.8, 1.2, 1.2> } }
  clipped_by { bounded_by }
  pigment { rgb <0.4, 1, 0.4> } rotate y*-25 translate <2.4, 0, 0.5> }
// A difference whose subtracted child is clipped: the hole is only half deep.
difference {
  box { <-0.8, -0.2, -0.8>, <0.8, 0.2, 0.8> }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.5 clipped_by { plane { -z, 0 } } }
  pigment { rgb <0.9, 0.3, 0.6> }
  rotate x*-30 translate <0, -0.5, -2> }
// A sphere clipped by an inverse sphere: a shell with a bite taken out.
sphere { 0, 0.6 clipped_by { sphere { <0.5, 0.3, -0.5>, 0.55 inverse } }
  pigment { rgb <1, 1, 0.3> } translate <-1.2, -0.35, -2.2> }
