camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
lathe { linear_spline 2000000000, <0,0>, <1,1> }
