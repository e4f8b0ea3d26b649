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
    adc_bailou