// mesh2_texture_list: a mesh2 with vertex, normal and face indices and a
// texture_list giving each face, or each corner, its own texture (colours are
// blended across a face when its three corners differ); plus a plain mesh of
// smooth_triangles, instanced twice with object { } and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.3, 0.35> }
camera { location <0, 3, -5> look_at <0, 0.6, 0> angle 50 }
light_source {