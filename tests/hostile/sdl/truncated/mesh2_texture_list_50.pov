// mesh2_texture_list: a mesh2 with vertex, normal and face indices and a
// texture_list giving each face, or each corner, its own texture (colours are
// blended across a face when its three corners differ); plus a plain mesh of
// smooth_triangles, instanced twice with object { } and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.3, 0.35> }
camera { location <0, 3, -5> look_at <0, 0.6, 0> angle 50 }
light_source { <3, 6, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }

mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.4, 0> }
  normal_vectors { 5, <-1, 0.5, -1>, <1, 0.5, -1>, <1, 0.5, 1>, <-1, 0.5, 1>, <0, 1, 0> }
  texture_list {
    3,
    texture { pigment { rgb <1, 0.2, 0.2