// glass_tir: glass over a checker floor. A right-angle glass prism whose
// hypotenuse meets the view rays at 45 degrees (beyond the 41.8 degree
// critical angle of ior 1.5) shows, by total internal reflection, the orange
// ball beside it; a tilted glass block shows TIR at its sides; a thick glass
// sphere with exponential absorption tints what it refracts.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
background { rgb <0.55, 0.65, 0.8> }

camera {
  location <0, 1.9, -7>
  right x*4/3
  up y
  look_at <0, 0.8, 0>
  angle 58
}

light_source { <-4, 10, -6> color rgb <1, 1, 1> }
light_source { <6, 6, -8> color rgb <0.35, 0.35, 0.35> }

plane {
  y, 0
  pigment { checker rgb <0.95, 0.9, 0.3> rgb <0.15, 0.3, 0.7> translate <0.5, 0.5, 0.5> scale 1.1 }
  finish { ambient 0.12 diffuse 0.75 }
}

// The right-angle prism: a box cut by the vertical plane z = x. Its front
// face (turned by -19 degrees) looks at the camera, its right face at the
// orange ball, and the
// hypotenuse (facing back-left) folds one view into the other.
intersection {
  box { <-1, 0, -1>, <1, 1.8, 1> }
  plane { <-1, 0, 1>, 0 }
  pigment { rgbf <0.95, 1, 0.97, 0.95> }
  finish { ambient 0 diffuse 0 specular 0.7 roughness 0.003 reflection 0.04 }
  interior { ior 1.5 fade_distance 2.5 fade_power 2 fade_color rgb <0.5, 0.95, 0.75> }
  scale 0.9
  rotate <0, -19, 0>
  translate <-2.4, 0.001, 0>
}

// An opaque ball to the prism's right, at its height.
sphere {
  <0.1, 0.75, 0.85>, 0.75
  pigment { rgb <0.95, 0.45, 0.08> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
}

// A glass block tilted so rays meet its side faces beyond the critical angle.
box {
  <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8>
  pigment { rgbf <1, 1, 1, 0.92> }
  finish { ambient 0 diffuse 0 specular 0.6 roughness 0.005 reflection { 0.02, 1 fresnel on } conserve_energy }
  interior { ior 1.5 fade_distance 1.2 fade_power 1 fade_color rgb <0.9, 0.5, 0.4> }
  rotate <30, 40, 20>
  translate <-0.6, 1.4, 4.2>
}

// A thick glass sphere with exponential absorption (fade_power 1001).
sphere {
  <2.5, 0.9, -0.4>, 0.9
  pigment { rgbf <0.9, 0.95, 1, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.8 phong_size 200 reflection { 0.03, 0.6 falloff 3 } }
  interior { ior 1.5 fade_distance 1.0 fade_power 1001 fade_color rgb <0.3, 0.5, 0.95> }
}
