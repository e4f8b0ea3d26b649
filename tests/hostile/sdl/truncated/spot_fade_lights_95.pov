// spot_fade_lights: a dim room corner lit by two spotlights (a soft white one
// and a hard-edged orange one with point_at, radius, falloff, tightness), a
// blue point light with fade_distance/fade_power near the floor, and a faint
// shadowless parallel fill light.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.3, 0.3, 0.3> }
background { rgb <0, 0, 0> }

camera {
  location <0, 4, -9>
  right x*4/3
  up y
  look_at <0, 0.8, 0>
  angle 55
}

// Soft white spot from above, with tightness.
light_source {
  <-1, 7, -2> color rgb <1, 1, 0.95>
  spotlight
  point_at <-1.2, 0, 0.8>
  radius 12 falloff 22 tightness 8
}

// Hard-edged orange spot from the right, aimed at the back wall.
light_source {
  <5, 3, -3> color rgb <1, 0.55, 0.15>
  spotlight
  point_at <1.5, 1.2, 4>
  radius 8 falloff 10 tightness 0
}

// Blue point light near the floor, fading with distance.
light_source {
  <2.6, 0.6, -1.2> color rgb <0.3, 0.5, 1.0>
  fade_distance 1.2 fade_power 2
}

// Faint parallel fill light, casting no shadows.
light_source {
  <-10, 10, -10> color rgb <0.08, 0.08, 0.08>
  parallel
  point_at <0, 0, 0>
  shadowless
}

// Floor and back wall.
plane {
  y, 0
  pigment { rgb <0.75, 0.75, 0.72> }
  finish { ambient 0.05 diffuse 0.8 }
}
plane {
  -z, -4.5
  pigment { rgb <0.7, 0.72, 0.75> }
  finish { ambient 0.05 diffuse 0.8 }
}

sphere {
  <-1.2, 0.8, 0.8>, 0.8
  pigment { rgb <0.9, 0.9, 0.9> }
  finish { ambient 0.05 diffuse 0.7 phong 0.7 phong_size 80 }
}
box {
  <0.4, 0, 0.5>, <1.6, 1.4, 1.7>
  pigment { rgb <0.3, 0.8, 0.35> }
  finish { ambient 0.05 diffuse 0.7 }
}
cylinder {
  <2.2, 0, -0.6>, <2.2, 1.8, -0.6>, 0.3
  pigment { rgb