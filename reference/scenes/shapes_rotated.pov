// shapes_rotated: the analytic primitives under rotation and non-uniform
// scale on a checker floor: a box, a closed and an open cylinder, a closed
// and an open cone, a torus and a disc with a hole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.45, 0.55, 0.7> }

camera {
  location <0, 3.6, -7.2>
  right x*4/3
  up y
  look_at <0, 0.7, 0.4>
  angle 62
}

light_source { <-5, 10, -8> color rgb <1, 1, 1> }
light_source { <7, 6, -4> color rgb <0.3, 0.3, 0.3> }

plane {
  y, -0.2
  pigment { checker rgb <0.8, 0.8, 0.75> rgb <0.3, 0.32, 0.35> translate <0.5, 0.5, 0.5> }
  finish { ambient 0.12 diffuse 0.7 }
}

// A box, scaled flat and turned on two axes.
box {
  <-1, -1, -1>, <1, 1, 1>
  pigment { rgb <0.85, 0.25, 0.2> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
  scale <0.9, 0.45, 0.6>
  rotate <25, 40, 10>
  translate <-3.0, 0.9, 1.6>
}

// A closed cylinder tipped over and squashed across its axis.
cylinder {
  <0, -0.8, 0>, <0, 0.8, 0>, 0.5
  pigment { rgb <0.2, 0.6, 0.9> }
  finish { ambient 0.1 diffuse 0.7 specular 0.5 roughness 0.02 }
  scale <1, 1, 0.5>
  rotate <0, 30, 65>
  translate <-1.1, 0.8, 1.8>
}

// An open cylinder (a tube), tilted so its inside shows.
cylinder {
  <0, 0, 0>, <0, 1.4, 0>, 0.45 open
  pigment { rgb <0.95, 0.8, 0.3> }
  finish { ambient 0.15 diffuse 0.7 phong 0.4 phong_size 30 }
  rotate <-40, 0, 15>
  translate <0.9, 0, 1.4>
}

// A closed cone lying on its side, stretched along its axis.
cone {
  <0, 0, 0>, 0.6, <0, 1, 0>, 0.15
  pigment { rgb <0.3, 0.8, 0.35> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 60 }
  scale <1, 1.6, 1>
  rotate <80, 0, 0>
  rotate <0, -30, 0>
  translate <2.9, 0.45, 1.8>
}

// An open cone (a cup, wide end up), leaning over.
cone {
  <0, 0, 0>, 0.25, <0, 0.8, 0>, 0.6 open
  pigment { rgb <0.7, 0.4, 0.85> }
  finish { ambient 0.15 diffuse 0.7 }
  rotate <0, 0, -20>
  translate <-2.0, 0, -0.9>
}

// A torus stood up and squeezed.
torus {
  0.7, 0.22
  pigment { rgb <0.9, 0.55, 0.15> }
  finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 80 }
  scale <1, 1, 0.6>
  rotate <70, 20, 0>
  translate <0.0, 0.85, -0.9>
}

// A disc with a hole, tilted towards the camera.
disc {
  <0, 0, 0>, <0, 1, 0>, 0.75, 0.35
  pigment { rgb <0.9, 0.9, 0.95> }
  finish { ambient 0.1 diffuse 0.7 specular 0.3 roughness 0.05 }
  scale <1.3, 1, 0.9>
  rotate <-60, 0, 20>
  translate <2.1, 0.85, -1.0>
}
