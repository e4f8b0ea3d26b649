// Layered textures: transmit/filter top layers over lower ones (lighting per layer, weighted by what the layers above let through), per-layer finishes, normals and reflection, a declared layered texture, and a layer added to a declared object.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7.5> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.3 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, 0
  texture { pigment { checker rgb 0.8 rgb 0.35 } }
  texture { pigment { gradient x color_map { [0 rgbt <1, 0, 0, 0.2>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <0, 0, 1, 0.4>] } scale 3 } }
}
#declare T_Layered = texture { pigment { rgb <0.2, 0.5, 0.2> } finish { phong 0.6 } }
  texture { pigment { bozo color_map { [0.4 rgbt <1, 1, 1, 1>] [0.6 rgbf <1, 0.9, 0.2, 0.6>] } scale 0.3 } finish { specular 0.8 roughness 0.01 } }
sphere { <-2.3, 1, 0>, 1 texture { T_Layered } }
sphere { <0, 1, 0>, 1
  texture { pigment { rgb <0.7, 0.3, 0.2> } normal { bumps 0.6 scale 0.2 } finish { diffuse 0.7 } }
  texture { pigment { marble turbulence 0.8 color_map { [0 rgbt <1, 1, 1, 0.1>] [0.5 rgbt <0.3, 0.3, 0.8, 0.7>] [1 rgbt 1] } } finish { reflection 0.25 phong 0.9 } scale 0.6 }
}
#declare Ball = sphere { <2.3, 1, 0>, 1 pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.4 } }
object { Ball texture { pigment { wood color_map { [0 rgbt <0.5, 0.2, 0.1, 0.3>] [1 rgbt 1] } scale 0.15 } normal { ripples 0.5 scale 0.3 } finish { phong 0.9 } } }
