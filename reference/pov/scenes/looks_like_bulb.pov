// looks_like: a glowing sphere attached to a light (moved to the light, turned with the light's later rotate, casting no shadow from any light), and a declared light with looks_like placed twice.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 1, 0> angle 55 }
light_source {
  <0, 2.5, 0>, rgb <1, 0.9, 0.7>
  looks_like { sphere { 0, 0.3 pigment { rgb <1, 0.9, 0.6> } finish { ambient 1 diffuse 0 } } translate <0, 0.2, 0> }
  rotate z*20
}
#declare Lamp = light_source {
  <0, 0, 0>, rgb 0.4
  looks_like { box { -0.2, 0.2 pigment { rgb <0.5, 0.7, 1> } finish { emission 0.8 } } }
}
light_source { Lamp translate <-2.5, 1.2, 1> }
light_source { Lamp translate <2.5, 0.8, -1> }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 0.7, 1.5>, 0.7 pigment { rgb <0.9, 0.5, 0.3> } }
box { <-0.5, 0, -2>, <0.5, 0.4, -1> pigment { rgb <0.4, 0.9, 0.5> } }
