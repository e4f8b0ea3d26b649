// Radiosity: a sphere on a coloured floor under a gradient sky_sphere and a sun, recursion_limit 1, gray_threshold.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08
    pretrace_end 0.005
    count 1000, 1600
    error_bound 0.12
    recursion_limit 1
    nearest_count 10
    low_error_factor 0.5
    minimum_reuse 0.005
    gray_threshold 0.3
    adc_bailout 0.005
  }
}

camera { location <0, 1.6, -4.5> look_at <0, 0.6, 0> angle 45 }
light_source { <-30, 50, -20> color rgb 0.9 }
sky_sphere {
  pigment { gradient y color_map { [0 color rgb <0.9, 0.9, 1.0>] [1 color rgb <0.25, 0.45, 1.0>] } }
}

plane { y, 0 pigment { rgb <0.85, 0.55, 0.25> } finish { diffuse 0.7 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.9 } finish { diffuse 0.8 } }
box { <-0.5, 0, -0.5>, <0.5, 0.6, 0.5> rotate y * 30 translate <-1.7, 0, 0.6>
      pigment { rgb <0.2, 0.4, 0.8> } finish { diffuse 0.8 } }
