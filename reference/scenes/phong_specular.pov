// phong_specular: five spheres on a grey floor lit by two lights, each with a
// different highlight model: phong, tight phong, specular (Blinn), brilliance
// and a metallic (pigment-tinted) highlight. Reference for Lucent's finish.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light rgb <1, 1, 1> }
background { rgb <0.04, 0.05, 0.09> }

camera {
  location <0, 2.6, -9.5>
  right x*4/3
  up y
  look_at <0, 0.7, 0>
  angle 52
}

light_source { <-6, 9, -7> color rgb <1, 1, 1> }
light_source { <8, 3.5, -3> color rgb <0.55, 0.5, 0.45> }

// The floor: matte, grey.
plane {
  y, 0
  pigment { rgb <0.45, 0.45, 0.42> }
  finish { ambient 0.08 diffuse 0.7 }
}

// 1. Broad phong highlight on red.
sphere {
  <-3.2, 0.75, 0>, 0.75
  pigment { rgb <0.8, 0.08, 0.06> }
  finish { ambient 0.1 diffuse 0.6 phong 0.9 phong_size 12 }
}

// 2. Tight phong highlight on green.
sphere {
  <-1.6, 0.75, 0.6>, 0.75
  pigment { rgb <0.1, 0.6, 0.15> }
  finish { ambient 0.1 diffuse 0.6 phong 1.0 phong_size 250 }
}

// 3. Specular (Blinn) highlight on blue.
sphere {
  <0, 0.75, 0>, 0.75
  pigment { rgb <0.1, 0.2, 0.85> }
  finish { ambient 0.1 diffuse 0.6 specular 0.8 roughness 0.02 }
}

// 4. High brilliance on white: a sharper diffuse falloff, plus a soft specular.
sphere {
  <1.6, 0.75, 0.6>, 0.75
  pigment { rgb <0.9, 0.9, 0.88> }
  finish { ambient 0.05 diffuse 0.9 brilliance 6 specular 0.3 roughness 0.1 }
}

// 5. Metallic gold: highlights tinted by the pigment.
sphere {
  <3.2, 0.75, 0>, 0.75
  pigment { rgb <0.9, 0.62, 0.15> }
  finish { ambient 0.1 diffuse 0.5 phong 0.9 phong_size 60 specular 0.5 roughness 0.01 metallic 1 brilliance 2 }
}
