// Stability suite, contact leaks (issue 6): objects resting on or passing
// through an opaque plane, with the only light on the far side of it. The
// test (tests/stability/test_stability_contact.cpp) declares S, T (scale and
// translation of everything) and L (1: the light on, 0: off) first. With the
// light behind the floor (scene 1) or behind the wall (scene 2), every point
// the camera sees is in shadow: any pixel brighter than the ambient-only
// render is light that leaked through a contact. The floor and the wall are
// top-level objects so that the test's control can make them no_shadow
// (Lucent ignores no_shadow on a union's member; POV-Ray does not).
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb 0 }
#if (SCENE = 1)
  // A sphere sitting exactly on the floor, a box standing on it (its bottom
  // face in the floor's plane), a cylinder lying on it; the light below.
  camera { location <0, 1.0, -5> * S + T look_at <0, 0.35, 0> * S + T angle 45 }
  light_source { <2.5, -3, -4> * S + T color rgb L }
  plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0.1 diffuse 0.9 } scale S translate T }
  union {
    sphere { <-1.2, 0.6, 0>, 0.6 pigment { color rgb <1, 0.4, 0.4> } }
    box { <-0.4, 0, -0.4>, <0.4, 0.7, 0.4> rotate y * 35 translate <0.5, 0, -0.2> pigment { color rgb <0.4, 1, 0.4> } }
    cylinder { <1.4, 0.3, -1.2>, <1.4, 0.3, 1.0>, 0.3 pigment { color rgb <0.4, 0.4, 1> } }
    finish { ambient 0.1 diffuse 0.9 }
    scale S translate T
  }
#else
  // A cylinder and a box passing through a wall; the light behind it.
  camera { location <-1.5, 0.8, -5> * S + T look_at <0, 0, 0> * S + T angle 45 }
  light_source { <-5, 2.5, 0.6> * S + T color rgb L }
  plane { -z, 0 pigment { color rgb 0.8 } finish { ambient 0.1 diffuse 0.9 } scale S translate T }
  union {
    cylinder { <-0.8, 0, -1.5>, <-0.8, 0, 1.5>, 0.4 pigment { color rgb <1, 0.4, 0.4> } }
    box { <0.2, -0.5, -1>, <1.2, 0.5, 1> rotate z * 20 pigment { color rgb <0.4, 1, 0.4> } }
    sphere { <0, -0.9, 0>, 0.5 pigment { color rgb <0.4, 0.4, 1> } }
    finish { ambient 0.1 diffuse 0.9 }
    scale S translate T
  }
#end
