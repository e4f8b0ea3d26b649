// Reference scene: object flags and the less common finish terms. Three
// spheres before a mirror wall: no_shadow (casts no shadow), no_image (seen
// only in the mirror and by its shadow), no_reflection (missing from the
// mirror); a disc lit only from behind but shown lit by double_illuminate; an
// emissive sphere; a gold sphere with metallic, exponent-shaped reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
background { rgb <0.1, 0.12, 0.18> }

camera {
  location <0, 2.2, -7>
  right x*4/3
  up y
  look_at <0, 0.9, 0>
  angle 55
}

light_source { <-3, 8, -5> color rgb <1, 1, 1> }
light_source { <2.5, 1.5, 2.5> color rgb <0.9, 0.6, 0.3> }

plane {
  y, 0
  pigment { checker rgb <0.85, 0.85, 0.8> rgb <0.25, 0.3, 0.35> }
  finish { ambient 0.1 diffuse 0.7 }
}

// The mirror wall.
box {
  <-6, 0, 3>, <6, 4, 3.2>
  pigment { rgb <0.2, 0.2, 0.25> }
  finish { ambient 0.02 diffuse 0.1 reflection 0.8 }
}

sphere {
  <-2.6, 0.6, 0>, 0.6
  pigment { rgb <0.9, 0.2, 0.15> }
  finish { ambient 0.1 diffuse 0.7 phong 0.4 }
  no_shadow
}

sphere {
  <-1.1, 0.6, -0.6>, 0.6
  pigment { rgb <0.2, 0.8, 0.25> }
  finish { ambient 0.1 diffuse 0.7 phong 0.4 }
  no_image
}

sphere {
  <0.4, 0.6, 0>, 0.6
  pigment { rgb <0.2, 0.35, 0.9> }
  finish { ambient 0.1 diffuse 0.7 phong 0.4 }
  no_reflection
}

disc {
  <2.0, 1.0, 1.5>, <0, 0, -1>, 0.7
  pigment { rgb <0.95, 0.95, 0.9> }
  finish { ambient 0.05 diffuse 0.8 }
  double_illuminate
}

sphere {
  <2.7, 0.45, -1.2>, 0.45
  pigment { rgb <1.0, 0.8, 0.3> }
  finish { ambient 0 diffuse 0.2 emission 0.6 }
}

sphere {
  <1.1, 0.5, -1.8>, 0.5
  pigment { rgb <0.95, 0.7, 0.25> }
  finish {
    ambient 0.05 diffuse 0.3 specular 0.6 roughness 0.01 metallic
    reflection { 0.1, 0.9 metallic 1 exponent 0.6 }
  }
}
