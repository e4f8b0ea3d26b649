// clock_default: the animation identifiers for a still image (clock, clock_delta, clock_on, frame_number, initial/final clock and frame) and image_width/image_height, driving positions and colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.25, 0.3> }
camera { location <0, 3, -7> look_at <0, 0.8, 0> right x * image_width / image_height angle 50 }
light_source { <4, 9, -6> color rgb 1 }

plane { y, 0 pigment { rgb <0.6, 0.6, 0.55> } }

// A still image: clock is 0 unless +K says otherwise, clock_on is off and
// the frame values are all 0.
#declare Spin = clock * 360 + 30;
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.5 + 0.4 * clock_on, 0.2> } }
#for (I, 0, 5)
  sphere { vrotate(<1.8, 0.3 + 0.1 * frame_number, 0>, y * (Spin + I * 60)), 0.3
    pigment { rgb <0.2, 0.4 + 0.1 * I, 0.9 - final_frame - initial_frame> } }
#end
box { <-0.3, 0, -0.3>, <0.3, 0.2 + clock_delta + final_clock + initial_clock, 0.3>
  translate <-2.6, 0, -1> pigment { rgb (image_width = 320 ? <0.3, 0.9, 0.3> : <0.9, 0.1, 0.1>) } }
