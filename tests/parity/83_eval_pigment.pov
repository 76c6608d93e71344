// Pattern pigments with their colour maps, through functions.inc's eval_pigment() (a
// `function { pigment { } }` called at a point): solid, checker, the block patterns' colour
// lists, POV-Ray's default maps, color_map's forms (declared, old two-value, colour_map,
// equal values, out of order, outside [0, 1]) and the pigment's modifiers and transforms.
#version 3.7;
#include "functions.inc"

#declare Points = array[5] {<0.3, -1.2, 2.5>, <-2.7, 0.45, 1.3>, <5.1, 3.3, -0.8>,
                            <0.9, 0.2, -1.7>, <0.25, 0.5, 0.75>}
#macro Show(Name, P)
    #for (I, 0, 4)
        #local C = eval_pigment(P, Points[I]);
        #debug concat(Name, " ", str(I, 0, 0), " ", vstr(5, C, ",", 0, 9), "\n")
    #end
#end

#declare Map = color_map { [0 rgb <1, 0, 0>] [0.5 rgbf <0, 1, 0, 0.5>] [1 rgbt <0, 0, 1, 0.3>] }

Show("solid", pigment { rgb <0.3, 0.6, 0.9> })
Show("solid_ft", pigment { rgbft <0.1, 0.2, 0.3, 0.4, 0.5> })
Show("checker", pigment { checker rgb <1, 0.5, 0> rgb <0, 0.25, 1> })
Show("checker_default", pigment { checker })
Show("checker_scaled", pigment { checker rgb 1 rgb 0 scale 0.7 translate <0.1, 0.2, 0.3> })
Show("hexagon", pigment { hexagon rgb <1, 0, 0> rgb <0, 1, 0> rgb <0, 0, 1> })
Show("hexagon_one", pigment { hexagon rgb 0.5 })
Show("brick", pigment { brick rgb 0.9 rgb <0.6, 0.2, 0.1> scale 0.3 })
Show("gradient_default", pigment { gradient x })
Show("gradient", pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } })
Show("gradient_declared", pigment { gradient <1, 1, 0> color_map { Map } scale 2 })
Show("gradient_colour_map", pigment { gradient z colour_map { [0.2 rgb 1] [0.8 rgb 0] } })
Show("gradient_old_form", pigment { gradient x color_map { [0 0.5 color rgb <1, 1, 0> color rgb <0, 1, 1>] [0.5 1 color rgb <0, 1, 1> color rgb <1, 0, 1>] } })
Show("gradient_step", pigment { gradient x color_map { [0.5 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] } })
Show("gradient_one_entry", pigment { gradient x color_map { [0.3 rgb <0.2, 0.4, 0.6>] } })
Show("gradient_out_of_order", pigment { gradient x color_map { [0.8 rgb 1] [0.2 rgb <1, 0, 0>] [0.6 rgb <0, 0, 1>] } })
Show("gradient_outside", pigment { gradient y color_map { [-0.5 rgb <1, 0, 0>] [1.5 rgb <0, 1, 0>] } })
Show("bozo_default", pigment { bozo })
Show("bozo", pigment { bozo color_map { [0 rgb <0.1, 0.2, 0.3>] [0.4 rgb <0.9, 0.5, 0.1>] [1 rgb 1] } scale 0.6 })
Show("bozo_turb", pigment { bozo turbulence 0.4 octaves 3 lambda 2.5 omega 0.6 color_map { Map } })
Show("bozo_ng1", pigment { bozo noise_generator 1 color_map { Map } })
Show("bozo_freq", pigment { bozo frequency 3 phase 0.2 sine_wave color_map { Map } })
Show("agate_default", pigment { agate })
Show("agate", pigment { agate agate_turb 0.6 color_map { [0 rgb <0.9, 0.8, 0.6>] [0.7 rgb <0.5, 0.3, 0.1>] [1 rgb 0] } })
Show("marble_default", pigment { marble })
Show("marble", pigment { marble turbulence 0.8 color_map { [0 rgb 0.9] [0.8 rgb <0.3, 0.3, 0.4>] [1 rgb <0.1, 0.1, 0.2>] } scale 1.5 rotate <0, 30, 10> })
Show("marble_ramp", pigment { marble ramp_wave color_map { Map } })
Show("wood_default", pigment { wood })
Show("wood", pigment { wood turbulence 0.1 color_map { [0 rgb <0.7, 0.4, 0.2>] [0.5 rgb <0.5, 0.25, 0.1>] [1 rgb <0.7, 0.4, 0.2>] } scale 0.2 })
Show("granite", pigment { granite color_map { [0 rgb 0] [0.3 rgb 0.5] [1 rgb 1] } scale 2 })
Show("radial_default", pigment { radial })
Show("onion", pigment { onion color_map { Map } translate <0.5, 0, 0> })
Show("leopard", pigment { leopard cubic_wave color_map { Map } scale 0.5 })
Show("spiral1", pigment { spiral1 3 color_map { Map } })
Show("ripples", pigment { ripples poly_wave 2 color_map { Map } })
#declare Base = pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } }
Show("declared_pigment", pigment { Base scale 3 })
Show("declared_new_map", pigment { Base color_map { Map } })
