// Normals: ripples and waves with frequency, phase and translate, on a reflective plane and spheres (perturbed reflection directions and highlights).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 10, -6> color rgb 1 }
background { rgb <0.5, 0.6, 0.9> }
plane { y, 0
  pigment { rgb <0.1, 0.25, 0.35> }
  normal { ripples 0.7 frequency 3 phase 0.25 translate <0.5, 0, 1> }
  finish { reflection 0.5 specular 0.6 roughness 0.01 }
}
sphere { <-1.5, 1.1, 1>, 1
  pigment { rgb <0.95, 0.6, 0.2> }
  normal { waves 0.8 frequency 4 scale 0.6 }
  finish { phong 0.9 phong_size 80 reflection 0.1 }
}
sphere { <1.5, 1.1, 1>, 1
  pigment { rgb <0.8, 0.25, 0.3> }
  normal { ripples 1.0 frequency 6 scale 0.5 turbulence 0.2 }
  finish { specular 0.8 roughness 0.005 }
}
