// The POV-Ray 3.7 values renderer/texture/pattern_value_test.cpp expects, measured with
//   povray +Irenderer/texture/pattern_value_test_values.pov -D -F +W8 +H8
// (#debug text on stderr: one line per case and point, "label index value").
// Generated with the test's cases; each pattern is read through function { pattern { } }.
#version 3.7;

#declare Points = array[4] {<0.3, -1.2, 2.5>, <-2.7, 0.45, 1.3>, <5.1, 3.3, -0.8>, <0.9, 0.2, -1.7>}
#declare F = function { pattern { bozo } }
#for (I, 0, 3) #debug concat("bozo ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo scale 0.8 } }
#for (I, 0, 3) #debug concat("bozo_scale ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo turbulence 0.3 octaves 4 } }
#for (I, 0, 3) #debug concat("bozo_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo noise_generator 1 } }
#for (I, 0, 3) #debug concat("bozo_ng1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo noise_generator 3 } }
#for (I, 0, 3) #debug concat("bozo_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo frequency 2 phase 0.25 } }
#for (I, 0, 3) #debug concat("bozo_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bozo sine_wave } }
#for (I, 0, 3) #debug concat("bozo_sine ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spotted } }
#for (I, 0, 3) #debug concat("spotted ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spotted noise_generator 3 scale <0.5, 1, 2> } }
#for (I, 0, 3) #debug concat("spotted_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bumps } }
#for (I, 0, 3) #debug concat("bumps ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { bumps turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6 } }
#for (I, 0, 3) #debug concat("bumps_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { dents } }
#for (I, 0, 3) #debug concat("dents ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { dents noise_generator 1 frequency 3 } }
#for (I, 0, 3) #debug concat("dents_ng1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { agate } }
#for (I, 0, 3) #debug concat("agate ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { agate agate_turb 0.5 scale 0.8 turbulence 0.3 octaves 4 } }
#for (I, 0, 3) #debug concat("agate_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { agate noise_generator 1 omega 0.7 } }
#for (I, 0, 3) #debug concat("agate_ng1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { agate noise_generator 3 turbulence <0.5, 0.1, 0.2> } }
#for (I, 0, 3) #debug concat("agate_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { granite } }
#for (I, 0, 3) #debug concat("granite ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { granite noise_generator 1 } }
#for (I, 0, 3) #debug concat("granite_ng1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { granite noise_generator 3 scale 0.5 } }
#for (I, 0, 3) #debug concat("granite_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { granite turbulence 0.2 } }
#for (I, 0, 3) #debug concat("granite_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wrinkles } }
#for (I, 0, 3) #debug concat("wrinkles ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wrinkles noise_generator 1 } }
#for (I, 0, 3) #debug concat("wrinkles_ng1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wrinkles noise_generator 3 cubic_wave } }
#for (I, 0, 3) #debug concat("wrinkles_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { marble } }
#for (I, 0, 3) #debug concat("marble ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { marble turbulence 0.5 } }
#for (I, 0, 3) #debug concat("marble_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { marble ramp_wave turbulence <0.7, 0.1, 0.1> lambda 2.1 omega 0.45 scale 2 } }
#for (I, 0, 3) #debug concat("marble_ramp ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { marble turbulence 0.5 noise_generator 3 } }
#for (I, 0, 3) #debug concat("marble_ng3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wood } }
#for (I, 0, 3) #debug concat("wood ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wood turbulence 0.1 } }
#for (I, 0, 3) #debug concat("wood_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { wood ramp_wave turbulence <0.1, 0.2, 0.3> octaves 3 } }
#for (I, 0, 3) #debug concat("wood_ramp ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { leopard } }
#for (I, 0, 3) #debug concat("leopard ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { leopard scale 0.3 turbulence 0.2 } }
#for (I, 0, 3) #debug concat("leopard_scale ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x } }
#for (I, 0, 3) #debug concat("gradient_x ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient <1, 2, -0.5> } }
#for (I, 0, 3) #debug concat("gradient_v ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient y frequency -1.5 phase 0.1 triangle_wave } }
#for (I, 0, 3) #debug concat("gradient_tri ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient z scallop_wave scale 3 } }
#for (I, 0, 3) #debug concat("gradient_scallop ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x cubic_wave frequency 0.7 } }
#for (I, 0, 3) #debug concat("gradient_cubic ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x poly_wave 2.5 scale 4 } }
#for (I, 0, 3) #debug concat("gradient_poly ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient <0, 1, 1> poly_wave 2.3 phase 0.37 } }
#for (I, 0, 3) #debug concat("gradient_poly_f ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x frequency 0 } }
#for (I, 0, 3) #debug concat("gradient_freq0 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { onion } }
#for (I, 0, 3) #debug concat("onion ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { onion turbulence 0.4 sine_wave } }
#for (I, 0, 3) #debug concat("onion_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spherical scale 3 } }
#for (I, 0, 3) #debug concat("spherical ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { cylindrical scale 3 } }
#for (I, 0, 3) #debug concat("cylindrical ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { boxed scale 6 } }
#for (I, 0, 3) #debug concat("boxed ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { planar scale 2 } }
#for (I, 0, 3) #debug concat("planar ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { radial } }
#for (I, 0, 3) #debug concat("radial ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { radial frequency 6 } }
#for (I, 0, 3) #debug concat("radial_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { ripples } }
#for (I, 0, 3) #debug concat("ripples ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { ripples frequency 2.5 phase 0.3 scale 0.4 } }
#for (I, 0, 3) #debug concat("ripples_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { waves } }
#for (I, 0, 3) #debug concat("waves ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { waves frequency 1.7 phase 0.6 triangle_wave } }
#for (I, 0, 3) #debug concat("waves_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { checker } }
#for (I, 0, 3) #debug concat("checker ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { checker scale 0.7 frequency 3 } }
#for (I, 0, 3) #debug concat("checker_scale ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { hexagon } }
#for (I, 0, 3) #debug concat("hexagon ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { hexagon phase 0.3 triangle_wave } }
#for (I, 0, 3) #debug concat("hexagon_wave ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { hexagon frequency 1.5 } }
#for (I, 0, 3) #debug concat("hexagon_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { hexagon scale 0.4 } }
#for (I, 0, 3) #debug concat("hexagon_scale ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { brick } }
#for (I, 0, 3) #debug concat("brick ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { brick frequency 2.5 phase 0.2 scale 0.3 } }
#for (I, 0, 3) #debug concat("brick_freq ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { brick brick_size <1, 0.5, 0.7> mortar 0.1 } }
#for (I, 0, 3) #debug concat("brick_size ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spiral1 5 } }
#for (I, 0, 3) #debug concat("spiral1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spiral2 3 turbulence 0.2 } }
#for (I, 0, 3) #debug concat("spiral2 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { spiral1 2 turbulence 0.3 scale 2 } }
#for (I, 0, 3) #debug concat("spiral1_turb ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { cells } }
#for (I, 0, 3) #debug concat("cells ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { crackle } }
#for (I, 0, 3) #debug concat("crackle ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { crackle metric 1 form <0.5, 0.2, 0.1> offset 0.2 } }
#for (I, 0, 3) #debug concat("crackle_m1 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { crackle metric 3 scale 0.7 } }
#for (I, 0, 3) #debug concat("crackle_m3 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { crackle solid } }
#for (I, 0, 3) #debug concat("crackle_solid ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { cubic } }
#for (I, 0, 3) #debug concat("cubic ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { quilted control0 0.2 control1 0.8 } }
#for (I, 0, 3) #debug concat("quilted ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { mandel 30 scale 3 } }
#for (I, 0, 3) #debug concat("mandel ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { mandel 20 exponent 5 exterior 6, 0.2 scale 4 } }
#for (I, 0, 3) #debug concat("mandel_e5 ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { julia <-0.7, 0.27>, 40 interior 1, 2 scale 4 } }
#for (I, 0, 3) #debug concat("julia ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { magnet 1 mandel 30 scale 2 } }
#for (I, 0, 3) #debug concat("magnet1m ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { magnet 2 julia <1.2, -0.4>, 30 scale 3 } }
#for (I, 0, 3) #debug concat("magnet2j ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x warp { repeat x * 0.7 flip x offset <0, 0.3, 0> } } }
#for (I, 0, 3) #debug concat("warp_repeat ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { onion warp { black_hole <0.5, 0, 0>, 3 strength 0.7 falloff 1.5 inverse } } }
#for (I, 0, 3) #debug concat("warp_black_hole ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient <1, 0.5, 0> warp { cylindrical orientation <1, 1, 0> dist_exp 0.5 } } }
#for (I, 0, 3) #debug concat("warp_cylindrical ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient <1, 1, 0> warp { toroidal major_radius 2 dist_exp 1 } } }
#for (I, 0, 3) #debug concat("warp_toroidal ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
#declare F = function { pattern { gradient x scale 0.5 warp { spherical } scale <1, 2, 1> warp { turbulence 0.3 } translate 0.2 turbulence 0.1 } }
#for (I, 0, 3) #debug concat("warp_order ", str(I, 0, 0), " ", str(F(Points[I].x, Points[I].y, Points[I].z), 0, 17), "\n") #end
#undef F
