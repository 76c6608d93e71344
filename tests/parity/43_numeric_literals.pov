// Numeric literal forms.
#version 3.7;
#macro F(V) #debug concat(str(V, 0, 6), "\n") #end
F(1e3)
F(1E+3)
F(1.e2)
F(.5e1)
F(2.5e-2)
F(0.000001)
F(123456.789)
F(007)
F(1e0)
F(-1e-3)
F(3 - -3)
