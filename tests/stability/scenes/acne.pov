// Stability suite, self-intersection and acne (issue 6): spheres on a
// checkered plane, a box, a torus, shadows, a mirror and a glass sphere.
// The test (tests/stability/test_stability_acne.cpp) declares S (a uniform
// scale) and T (a translation) before this text; everything (camera, lights,
// objects and their textures) is scaled by S and then moved by T, so every
// placement must render the same image.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 2.2, -6.5> * S + T look_at <0, 0.7, 0> * S + T angle 52 }
light_source { <4, 7, -5> * S + T color rgb 1 }
light_source { <-6, 5, -2> * S + T color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
union {
  plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } finish { ambient 0.1 diffuse 0.8 } }
  sphere { <-1.6, 0.7, 0.4>, 0.7
    pigment { color rgb <0.8, 0.2, 0.2> } finish { ambient 0.1 diffuse 0.7 specular 0.6 roughness 0.02 } }
  sphere { <0.2, 0.8, 1.2>, 0.8
    pigment { color rgb 0.95 } finish { ambient 0 diffuse 0.05 reflection 0.9 } }
  sphere { <1.3, 0.55, -0.6>, 0.55
    pigment { color rgbf <0.95, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.05 reflection 0.1 }
    interior { ior 1.5 } }
  box { <-0.5, 0, -0.5>, <0.5, 0.8, 0.5> rotate y * 30 translate <-0.2, 0, -1.3>
    pigment { color rgb <0.2, 0.6, 0.3> } finish { ambient 0.1 diffuse 0.7 } }
  torus { 0.6, 0.2 rotate x * 20 translate <2.4, 0.5, 1.6>
    pigment { color rgb <0.9, 0.7, 0.2> } finish { ambient 0.1 diffuse 0.7 phong 0.5 } }
  scale S translate T
}
