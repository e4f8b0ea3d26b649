// whitted_classic: Whitted's 1980 picture - a red/yellow checkered floor, an opaque
// mirror-like ball behind a clear, hollow glass ball, one light, sky background.
// suite: aa
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { rgb <0.25, 0.45, 0.9> }

camera {
  location <0, 1.6, -6>
  look_at <0.3, 1.0, 0>
  angle 50
}

light_source { <-4, 8, -6> color rgb 1 }

plane {
  y, 0
  pigment { checker rgb <0.9, 0.1, 0.05> rgb <0.95, 0.85, 0.1> scale 1.0 }
  finish { ambient 0.15 diffuse 0.8 }
}

// The opaque ball: a little diffuse, mostly mirror.
sphere {
  <1.4, 1.3, 2.2>, 1.1
  pigment { rgb <0.7, 0.7, 0.75> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 80 reflection 0.7 }
}

// The glass ball: a thin hollow shell (a sphere minus a smaller one), as in
// Whitted's picture, so the floor behind it is barely bent.
difference {
  sphere { <-0.5, 1.2, 0>, 1.0 }
  sphere { <-0.5, 1.2, 0>, 0.93 }
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 120 reflection 0.1 }
  interior { ior 1.5 }
}
