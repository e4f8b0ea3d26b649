// blob_components: blob with sphere and cylinder components, negative strength, the old component syntax, threshold, translate on a component, sturm
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -9> look_at <0, 0.5, 0> }
light_source { <-6, 12, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.8 } }
blob { threshold 0.6
  sphere { <0, 0, 0>, 1, 1 }
  sphere { <0.9, 0.3, 0>, 0.9, strength 1 }
  sphere { <0.2, 0.9, -0.3>, 0.6, -1.5 }
  cylinder { <-1.5, -0.5, 0>, <-1.5, 1.2, 0>, 0.6, 1 }
  pigment { rgb <1, 0.6, 0.2> } finish { phong 0.5 } translate <-1.5, 0, 0> }
blob { threshold 0.3
  component 1, 0.9, <0, 0, 0>
  component 1, 0.9, <0.8, 0, 0>
  cylinder { <0, 0, 0>, <1, 1, 1>, 0.4, 1.5 translate <0.5, 0.2, 0> }
  sturm
  pigment { rgb <0.3, 0.7, 1> } finish { specular 0.5 } rotate y*30 translate <2, 0, 0.5> }
