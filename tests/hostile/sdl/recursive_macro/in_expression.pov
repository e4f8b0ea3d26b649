camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
#macro M(X) (M(X + 1) + 1) #end
sphere { 0, M(0) }
