// functions_and_trace: user functions (with select, min, max, pow, trig and functions.inc's f_sphere) and trace(), inside(), min_extent(), max_extent() placing objects on a CSG object's real surface.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
background { rgb <0.55, 0.65, 0.85> }
camera { location <0, 5, -8> look_at <0, 0.8, 0> angle 45 }
light_source { <6, 10, -5> color rgb 1 }
light_source { <-6, 5, -3> color rgb 0.35 shadowless }

plane { y, 0 pigment { rgb <0.75, 0.75, 0.7> } }

// A lumpy target: a sphere with a box cut out, resting on the floor.
#declare Target = difference {
  sphere { <0, 1.4, 0>, 1.4 }
  box { <-0.6, 1.6, -2>, <0.6, 3, 0> }
}
object { Target pigment { rgb <0.9, 0.6, 0.3> } finish { phong 0.4 } }

// Heights and sizes from user functions.
#declare Wave = function(a, b) { 0.5 + 0.4 * sin(a * 2) * cos(b) }
#declare Size = function(i) { max(0.06, min(0.16, 0.05 + 0.02 * pow(i, 0.8))) }
#declare Pick = function(v) { select(v - 0.5, 0, 1) }
#declare Dist = function { f_sphere(x, y, z, 1.4) }

// Studs shot at the target from a ring around it; each lands where the ray
// meets the real surface and sits along its normal.
#declare N = <0, 0, 0>;
#declare Lo = min_extent(Target);
#declare Hi = max_extent(Target);
#for (I, 0, 23)
  #declare A = radians(I * 15);
  #declare From = <4 * sin(A), Lo.y + (Hi.y - Lo.y) * Wave(A, I), -4 * cos(A)>;
  #declare Hit = trace(Target, From, <0, 1.4, 0> - From, N);
  #if (vlength(N) > 0)
    #declare Big = Pick(Wave(A, I));
    sphere { Hit + N * Size(I) * 0.5, Size(I) * (1 + 0.4 * Big)
      pigment { rgb (Big ? <0.2, 0.4, 1> : <0.2, 0.9, 0.3>) } }
  #end
#end

// A row of balls: red where inside() says the centre is in the target, and
// scaled by the distance function f_sphere gives.
#for (I, 0, 8)
  #declare P = <-2 + I * 0.5, 1.0, -0.2>;
  #declare R = 0.08 + 0.04 * abs(Dist(P.x, P.y - 1.4, P.z));
  sphere { P + <0, 0, -1.8>, R
    pigment { rgb (inside(Target, P) ? <1, 0.1, 0.1> : <0.95, 0.95, 0.95>) } }
#end

// Markers at the bounding box corners on the floor.
cylinder { <Lo.x, 0, Lo.z>, <Lo.x, 0.3, Lo.z>, 0.05 pigment { rgb <0.3, 0.3, 0.3> } }
cylinder { <Hi.x, 0, Lo.z>, <Hi.x, 0.3, Lo.z>, 0.05 pigment { rgb <0.3, 0.3, 0.3> } }
