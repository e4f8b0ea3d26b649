// colour_map_waves: colour maps through the wave types (ramp, sine, triangle,
// scallop, cubic, poly) with frequency and phase, chosen by #switch inside a
// macro, and onion with triangle_wave and turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at 0 angle 60 }
light_source { <0, 3, -10> color rgb 1 }
background { rgb 0.1 }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.6>] [0.5 rgb <0.9, 0.9, 0.3>] [1 rgb <0.8, 0.1, 0.1>] }
#macro Strip(Y, Wave)
  box { <-4.5, Y - 0.45, 0>, <4.5, Y + 0.45, 0.1>
        pigment { gradient x color_map { Map }
          #switch (Wave)
            #case (0) ramp_wave #break
            #case (1) sine_wave #break
            #case (2) triangle_wave #break
            #case (3) scallop_wave #break
            #case (4) cubic_wave #break
            #else poly_wave 3
          #end
          frequency 0.5 phase 0.1 scale 2 }
        finish { ambient 0.3 diffuse 0.7 } }
#end
#for (W, 0, 5)
  Strip(3.5 - W, W)
#end
box { <-4.5, -3.9, 0>, <4.5, -2.1, 0.1>
  pigment { onion color_map { Map } triangle_wave frequency 3 turbulence 0.2 scale 2 }
  finish { ambient 0.3 diffuse 0.7 }
}
