camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
plane { y, -1 pigment { rgb 1 } }
light_source { <0, 3, 0>, 1 area_light x, z, 100000, 100000 }
