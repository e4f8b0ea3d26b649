// Legacy gamma: #version 3.6 and no assumed_gamma, so POV-Ray 3.7 turns gamma handling off and writes working values unencoded.
#version 3.6;
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 8, -5>, rgb 1 }
background { rgb <0.3, 0.5, 0.7> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.2, 0.3, 0.2> } }
sphere { <-1.2, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.8 } }
sphere { <1.2, 1, 0.5>, 1 pigment { rgb <0.3, 0.6, 0.9> } finish { specular 0.6 roughness 0.02 } }
