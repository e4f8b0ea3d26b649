camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
#declare I = 0;
#while (I < 1)
 #switch (I)
  #case (5) #declare I = 2; #break
 #end
#end
