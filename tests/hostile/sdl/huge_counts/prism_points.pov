camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
prism { linear_sweep linear_spline 0, 1, 1000000000, <0,0>, <1,0>, <0,1> }
