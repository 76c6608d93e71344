// srgb, srgbf, srgbt, srgbft: sRGB-encoded red, green and blue, decoded to linear light and
// encoded for assumed_gamma 2.2, in single precision as POV-Ray computes them.
global_settings { assumed_gamma 2.2 }
#macro Show(C) #debug concat(vstr(5, C, ",", 0, 9), "\n") #end
Show(srgb <0.5, 0.04, 1>)
Show(srgb <0.1, 0.7, 0.9>)
Show(srgb <0.04045, 0.0031308, 0.001>)
Show(srgb <0, 1, 0.999>)
Show(srgb <-0.2, 1.5, 2>)
Show(srgb 0.5)
Show(srgb <0.5, 0.5, 0.5> * 2)
Show(srgbf <0.2, 0.7, 0.01, 0.5>)
Show(srgbt <0.9, 0.3, 0.6, 0.25>)
Show(srgbft <0.5, 0.04, 1, 0.3, 0.2>)
Show(color srgb <0.1, 0.2, 0.3> filter 0.5)
Show(colour srgbt 0.35)
#declare C = srgb <0.25, 0.5, 0.75>;
#debug concat(str(C.red, 0, 9), " ", str(C.green, 0, 9), " ", str(C.blue, 0, 9), "\n")
