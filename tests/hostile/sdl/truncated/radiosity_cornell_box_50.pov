// Radiosity: a Cornell-like box (red and green walls) lit by one point light, colour bleeding, recursion_limit 2.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08
    pretrace_end 0.005
    count 1200
    error_bound 0.15
    recursion_limit 2
    nearest_count 10
    low_error_factor 0.5
    minimum_reuse 0.005
    adc_bailout 0.005
    brightness 1
  }
}

camera { location <0, 1, -2.9> look_at <0, 1, 0> angle 52 }
light_source { <0, 1.85, -0.1> color rgb 1.1 }

#declare Matte = finish { ambient 0.2 diffuse 0.75 };  // ambient is ignored under radiosity
#declare White = texture {