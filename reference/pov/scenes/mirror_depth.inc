// mirror_depth.inc: the lecture's depth slides - two facing mirrors with an object
// between them. The including scene declares Depth (max_trace_level); each
// extra level adds one more reflection of a reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level Depth adc_bailout 0 }
background { rgb <0.05, 0.05, 0.1> }

camera {
  location <1.3, 1.4, -2.0>
  look_at <-0.4, 0.9, 2>
  angle 60
}

light_source { <2, 5, -4> color rgb 1 }
light_source { <-3, 4, 2> color rgb 0.4 }

plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 scale 0.5 } finish { ambient 0.1 diffuse 0.7 } }

// Two mirrors facing each other across the object, slightly tilted so the
// reflections walk off sideways instead of stacking on one another.
#declare Mirror = box {
  <-2, 0, -0.02>, <2, 2.5, 0.02>
  pigment { rgb <0.1, 0.12, 0.1> }
  finish { ambient 0.3 diffuse 0.05 reflection 0.9 }
}
object { Mirror rotate y * 4 translate z * 2 }
object { Mirror rotate y * -4 translate z * -2.5 }

// The object: a teapot-like lump - body, lid knob, spout and handle.
union {
  sphere { <0, 0.55, 0>, 0.55 scale <1, 0.8, 1> }
  sphere { <0, 0.98, 0>, 0.1 }
  cylinder { <0.45, 0.5, 0>, <0.85, 0.85, 0>, 0.07 }
  torus { 0.22, 0.05 rotate x * 90 translate <-0.55, 0.5, 0> }
  pigment { rgb <0.9, 0.5, 0.15> }
  finish { ambient 0.2 diffuse 0.7 phong 0.6 phong_size 40 }
  translate <-0.3, 0, 0.2>
}
