// Radiosity: a room with no light_source, lit only by an emission panel and an emitting sphere, recursion_limit 2.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08
    pretrace_end 0.005
    count 1500
    error_bound 0.12
    recursion_limit 2
    nearest_count 10
    low_error_factor 0.5
    minimum_reuse 0.005
    adc_bailout 0.005
  }
}

camera { location <0, 1.2, -3.2> look_at <0, 0.8, 0> angle 55 }

#declare Wall = texture { pigment { rgb 0.75 } finish { ambient 0.3 diffuse 0.8 } };
box { <-2, -0.05, -3.5>, <2, 0, 2> texture { Wall } }
box { <-2, 0, 1.5>, <2, 2.5, 1.55> texture { Wall } }
box { <-2.05, 0, -3.5>, <-2, 2.5, 1.55> pigment { rgb <0.7, 0.7, 0.3> } finish { diffuse 0.8 } }
// The emitters: a panel on the back wall and a small sphere; no diffuse, so they gather nothing.
box { <-1.2, 1.5, 1.45>, <0.4, 2.2, 1.5> pigment { rgb 1 } finish { ambient 0 emission 2.5 diffuse 0 } }
sphere { <1.2, 0.3, 0.2>, 0.3 pigment { rgb <1, 0.6, 0.3> } finish { ambient 0 emission 1.5 diffuse 0 } }
sphere { <-0.3, 0.5, 0.2>, 0.5 texture { Wall } }
box { <-0.3, 0, -0.3>, <0.3, 0.5, 0.3> rotate y * 20 translate <0.6, 0, -0.9> texture { Wall } }
