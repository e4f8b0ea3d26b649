// polygon_star: polygon with several closed sub-polygons (even-odd holes), an unclosed one closed by the parser, 2D points, rotated and scaled
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.6, 0> }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { checker rgb 0.25 rgb 0.75 } }
// A five-pointed star (pentagram order: the centre is a hole by even-odd).
#declare R = 1.4;
polygon { 6,
  #for (I, 0, 4)
    <R*sin(radians(I*144)), R*cos(radians(I*144)), 0>,
  #end
  <0, R, 0>
  pigment { rgb <1, 0.8, 0.2> } finish { phong 0.6 }
  translate <-1.6, 1.2, 0> rotate y*-15 }
// A frame: outer square and inner square hole, then an island inside the hole.
polygon { 15,
  <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>,
  <-0.7,-0.7>, <0.7,-0.7>, <0.7,0.7>, <-0.7,0.7>, <-0.7,-0.7>,
  <-0.3,-0.3>, <0.3,-0.3>, <0.3,0.3>, <-0.3,0.3>, <-0.3,-0.3>
  pigment { rgb <0.2, 0.6, 1> } finish { specular 0.4 }
  scale <1, 1.2, 1> rotate <-20, 25, 0> translate <1.6, 1, 0> }
// Lying flat, not closed in the source (the parser closes it).
polygon { 4, <-1, 0, -1>, <1, 0, -1.3>, <0.5, 0, 0.8>, <-0.8, 0, 0.5>
  pigment { rgb <0.9, 0.2, 0.3> } translate <0, -0.6, -1.5> }
