// superellipsoid_row: superellipsoid with a range of e and n (boxy, round, pinched, star-like), scaled and rotated
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.5, 0> }
light_source { <-6, 12, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.8 } }
#declare Es = array[5] { 0.1, 0.5, 1, 2, 3 };
#declare Ns = array[2] { 0.25, 1.5 };
#for (J, 0, 1)
  #for (I, 0, 4)
    superellipsoid { <Es[I], Ns[J]>
      pigment { rgb <1 - I/5, 0.4 + 0.5*J, 0.2 + I/6> } finish { phong 0.5 }
      scale 0.75 rotate <30, 20 + I*10, 0> translate <(I - 2)*1.9, 1.2 - J*2, J*1.5> }
  #end
#end
