// Stability suite, grazing rays in an image (issue 6): a sphere of radius
// 1e7 as the ground, seen to the horizon from H above it (VIEW 1), and a
// sphere of radius 1e-3 1e6 away, seen through a camera whose field of view
// is 5e-9 across (VIEW 2). The test (tests/stability/test_stability_horizon.cpp)
// declares H and VIEW first, and scores each pixel against the class (sky,
// lit ground, far sphere) that a long double tracer gives for its ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb 0 }
#if (VIEW = 1)
  // 0.01 rad high: the horizon (sqrt(2 H / 1e7) below level) falls a few rows
  // below the middle for H = 1 and is resolved to a row for H = 0.01.
  camera { location <0, H, 0> direction <0, 0, 1> right <0.01333333333333333, 0, 0> up <0, 0.01, 0> }
#else
  camera { location <0, H, 0> direction <0, 0.002, 1> right <4e-9, 0, 0> up <0, 3e-9, 0> }
#end
light_source { <0, 1e6, 0> color rgb 1 }
sphere { <0, -1e7, 0>, 1e7 pigment { color rgb <0, 1, 0> } finish { ambient 0.1 diffuse 0.9 } }
sphere { <0, H + 2000, 1e6>, 1e-3 pigment { color rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
