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