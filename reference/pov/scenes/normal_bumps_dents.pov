// Normals: bumps, dents and wrinkles (bump_size after the pattern and as bump_size), scaled and rotated normals, no_bump_scale, and normals on a declared texture and from #default.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { normal { bumps 0.05 scale 0.1 } }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 9, -7> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
#declare T_Dented = texture {
  pigment { rgb <0.25, 0.55, 0.9> }
  normal { dents 1.5 scale 0.35 }
  finish { specular 0.7 roughness 0.02 reflection 0.15 }
}
plane { y, 0 pigment { rgb <0.75, 0.72, 0.65> } finish { diffuse 0.8 } }
sphere { <-2.3, 1, 0>, 1
  pigment { rgb <0.9, 0.45, 0.2> }
  normal { bumps 0.9 scale 0.25 rotate <20, 30, 0> }
  finish { phong 0.8 phong_size 60 }
}
sphere { <0, 1, 0>, 1 texture { T_Dented } }
sphere { <2.3, 1, 0>, 1
  pigment { rgb <0.4, 0.8, 0.35> }
  normal { wrinkles bump_size 1.2 scale <0.5, 0.2, 0.5> }
  finish { specular 0.5 }
}
box { <-3.5, 0, 1.8>, <3.5, 0.6, 2.4>
  pigment { rgb 0.8 }
  normal { bumps 0.6 scale 0.15 no_bump_scale }
  finish { phong 0.5 }
}
