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
#declare White = texture { pigment { rgb 0.8 } finish { Matte } };

box { <-1.05, -0.05, -1.05>, <1.05, 0, 1.05> texture { White } }   // floor
box { <-1.05, 2, -1.05>, <1.05, 2.05, 1.05> texture { White } }    // ceiling
box { <-1.05, 0, 1>, <1.05, 2, 1.05> texture { White } }           // back wall
box { <-1.05, 0, -1.05>, <-1, 2, 1> pigment { rgb <0.75, 0.12, 0.1> } finish { Matte } }
box { <1, 0, -1.05>, <1.05, 2, 1> pigment { rgb <0.12, 0.6, 0.15> } finish { Matte } }
box { <-0.3, 0, -0.3>, <0.3, 1.2, 0.3> rotate y * 25 translate <-0.4, 0, 0.35> texture { Wh