camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
#macro F(N) #if (N < 60) F(N + 1) F(N + 1) #end #end
F(0)
