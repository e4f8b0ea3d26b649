// csg_difference_merge: CSG over a checker floor. Left: a box minus a sphere
// (the cut faces take the sphere's orange texture). Middle: a sphere drilled
// by two cylinders. Right: three overlapping tinted glass spheres, as a merge
// (far right) with no internal faces and as a union (left of it) whose internal faces
// show as darker, highlighted lenses.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { rgb <0.5, 0.6, 0.75> }

camera {
  location <0.2, 3.4, -8.5>
  right x*4/3
  up y
  look_at <0.1, 0.8, 0.5>
  angle 60
}

light_source { <-5, 9, -7> color rgb <1, 1, 1> }
light_source { <6, 5, -5> color rgb <0.3, 0.3, 0.32> }

plane {
  y, 0
  pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.35, 0.35, 0.4> translate <0.5, 0.5, 0.5> }
  finish { ambient 0.12 diffuse 0.7 }
}

// Box minus sphere: only the corners and edges of the box remain.
difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  sphere {
    <0, 0, 0>, 1.3
    pigment { rgb <1, 0.55, 0.1> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 phong_size 30 }
  }
  pigment { rgb <0.3, 0.55, 0.9> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 60 }
  rotate <0, 35, 0>
  translate <-3.1, 1, 0.8>
}

// Sphere minus two crossing cylinders.
difference {
  sphere { <0, 0, 0>, 1 }
  cylinder { <0, -1.5, 0>, <0, 1.5, 0>, 0.45 }
  cylinder { <-1.5, 0, 0>, <1.5, 0, 0>, 0.35 }
  pigment { rgb <0.85, 0.2, 0.25> }
  finish { ambient 0.1 diffuse 0.7 specular 0.5 roughness 0.02 }
  rotate <-35, 25, 0>
  translate <-0.9, 1, 0.3>
}

// Three overlapping glass spheres: a merge on the right...
merge {
  sphere { <-0.45, 0, 0>, 0.6 }
  sphere { <0.45, 0, 0>, 0.6 }
  sphere { <0, 0.65, 0>, 0.55 }
  pigment { rgbf <0.35, 0.9, 0.55, 0.9> }
  finish { ambient 0 diffuse 0.1 phong 0.8 phong_size 120 }
  interior { ior 1.1 }
  translate <3.3, 0.6, 0.6>
}

// ...and the same spheres as a union to its left.
union {
  sphere { <-0.45, 0, 0>, 0.6 }
  sphere { <0.45, 0, 0>, 0.6 }
  sphere { <0, 0.65, 0>, 0.55 }
  pigment { rgbf <0.35, 0.9, 0.55, 0.9> }
  fi