// patterns: POV-Ray 3.7 pigment patterns on five spheres over a hexagon
// floor: marble with turbulence, wood, granite, agate (default colour map)
// and bozo, plus a gradient with a sine wave on a box. Reference for
// Lucent's noise, turbulence, wave types and colour-map lookup.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
background { rgb <0.1, 0.12, 0.18> }

camera {
  location <0, 3.2, -9>
  right x*4/3
  up y
  look_at <0, 0.8, 0>
  angle 50
}

light_source { <-5, 9, -7> color rgb <1, 1, 1> }

// Hexagon floor, three tones, hexagons 0.6 units across the flats.
plane {
  y, 0
  pigment { hexagon rgb <0.75, 0.72, 0.65>, rgb <0.35, 0.38, 0.45>, rgb <0.55, 0.3, 0.25> scale 0.6 }
  finish { ambient 0.15 diffuse 0.7 }
}

// 1. Marble with turbulence, white veined with blue-grey.
sphere {
  <-3.4, 0.8, 0.4>, 0.8
  pigment {
    marble turbulence 0.8
    color_map { [0 rgb <0.95, 0.95, 0.92>] [0.6 rgb <0.75, 0.78, 0.82>] [1 rgb <0.15, 0.2, 0.35>] }
    scale 0.6
  }
  finish { ambient 0.15 diffuse 0.7 }
}

// 2. Wood rings along z, a little turbulence, rotated to show the grain.
sphere {
  <-1.7, 0.8, -0.6>, 0.8
  pigment {
    wood turbulence 0.05
    color_map { [0 rgb <0.85, 0.6, 0.3>] [0.7 rgb <0.6, 0.35, 0.15>] [1 rgb <0.35, 0.18, 0.06>] }
    scale 0.15 rotate <70, 20, 0>
  }
  finish { ambient 0.15 diffuse 0.7 }
}

// 3. Granite through a speckled grey map.
sphere {
  <0, 0.8, 0.6>, 0.8
  pigment {
    granite
    color_map { [0 rgb <0.9, 0.88, 0.85>] [0.4 rgb <0.55, 0.5, 0.5>] [0.55 rgb <0.2, 0.15, 0.15>] [1 rgb 0] }
    scale 1.5
  }
  finish { ambient 0.15 diffuse 0.7 }
}

// 4. Agate with POV-Ray's default agate colour map.
sphere {
  <1.7, 0.8, -0.6>, 0.8
  pigment { agate scale 0.5 }
  finish { ambient 0.15 diffuse 0.7 }
}

// 5. Bozo in green and gold bands.
sphere {
  <3.4, 0.8, 0.4>, 0.8
  pigment {
    bozo
    color_map { [0 rgb <0.1, 0.35, 0.1>] [0.5 rgb <0.5, 0.7, 0.2>] [0.5 rgb <0.9, 0.75, 0.2>] [1 rgb <0.6, 0.4, 0.05>] }
    scale 0.35
  }
  finish { ambient 0.15 diffuse 0.7 }
}

// A box behind, striped by a gradient with a sine wave, three stripes a unit.
box {
  <-1.5, 0, 2.5>, <1.5, 1.2, 3>
  pigment {
    gradient x sine_wave frequency 3
    color_map { [0 rgb <0.2, 0.25, 0.6>] [1 rgb <0.9, 0.9, 0.95>] }
  }
  finish { ambient 0.15 diffuse 0.7 }
}
