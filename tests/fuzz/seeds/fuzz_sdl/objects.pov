camera { location <0, 2, -5> look_at 0 angle 50 }
light_source { <5, 5, -5> color rgb 1 area_light x, y, 2, 2 }
#declare T = texture { pigment { checker rgb 1, rgb 0 scale 0.5 } finish { phong 0.5 reflection 0.2 } };
union {
  sphere { 0, 1 texture { T } }
  box { <-1, -1, -1>, <1, 1, 1> translate 2*x }
  difference { cylinder { -y, y, 0.5 } torus { 0.5, 0.1 } }
  mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }
  isosurface { function { x*x + y*y + z*z - 1 } max_gradient 2 }
  rotate 30*y
}
plane { y, -1 pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } } normal { bumps 0.3 } }
fog { distance 10 color rgb 0.5 }
