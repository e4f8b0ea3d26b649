// triangle_mesh: an octahedron mesh whose upper four faces are smooth
// triangles (vertex normals along the vertex directions) and lower four flat
// triangles, placed twice (scaled and turned), plus a standalone triangle and
// a standalone smooth triangle, on a checker floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.4, 0.5, 0.65> }

camera {
  location <0, 3, -7.5>
  right x*4/3
  up y
  look_at <0, 1, 0.5>
  angle 56
}

light_source { <-5, 9, -6> color rgb <1, 1, 1> }
light_source { <6, 4, -6> color rgb <0.35, 0.35, 0.35> }

plane {
  y, 0
  pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.25, 0.3, 0.35> translate <0.5, 0.5, 0.5> scale 1.2 }
  finish { ambient 0.12 diffuse 0.7 }
}

#declare Octahedron = mesh {
  // Upper half: smooth.
  smooth_triangle { <0, 1.3, 0>, <0, 1, 0>, <1, 0, 0>, <1, 0, 0>, <0, 0, 1>, <0, 0, 1> }
  smooth_triangle { <0, 1.3, 0>, <0, 1, 0>, <0, 0, 1>, <0, 0, 1>, <-1, 0, 0>, <-1, 0, 0> }
  smooth_triangle { <0, 1.3, 0>, <0, 1, 0>, <-1, 0, 0>, <-1, 0, 0>, <0, 0, -1>, <0, 0, -1> }
  smooth_triangle { <0, 1.3, 0>, <0, 1, 0>, <0, 0, -1>, <0, 0, -1>, <1, 0, 0>, <1, 0, 0> }
  // Lower half: flat.
  triangle { <0, -1.3, 0>, <0, 0, 1>, <1, 0, 0> }
  triangle { <0, -1.3, 0>, <-1, 0, 0>, <0, 0, 1> }
  triangle { <0, -1.3, 0>, <0, 0, -1>, <-1, 0, 0> }
  triangle { <0, -1.3, 0>, <1, 0, 0>, <0, 0, -1> }
}

object {
  Octahedron
  pigment { rgb <0.9, 0.3, 0.2> }
  finish { ambient 0.1 diffuse 0.7 phong 0.7 phong_size 50 }
  rotate <0, 25, 0>
  translate <-1.4, 1.3, 0>
}

object {
  Octahedron
  pigment { rgb <0.25, 0.55, 0.9> }
  finish { ambient 0.1 diffuse 0.7 specular 0.6 roughness 0.02 }
  scale <0.8, 0.7, 0.8>
  rotate <20, -30, 15>
  translate <1.6, 1.1, -0.4>
}

// A standalone flat triangle standing at the back left.
triangle {
  <-4, 0, 2.5>, <-1.2, 0, 3.6>, <-2.8, 2.8, 3.2>
  pigment { rgb <0.95, 0.8, 0.3> }
  finish { ambient 0.1 diffuse 0.7 }
}

// A standalone smooth triangle at the back right, its normals fanned out.
smooth_triangle {
  <0.8, 0, 3>, <-0.6, 0.2, -1>,
  <4, 0, 2.4>, <0.6, 0.2, -1>,
  <2.6, 2.8, 3.3>, <0, 1, -0.7>
  pigment { rgb <0.4, 0.85, 0.45> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 20 }
}
