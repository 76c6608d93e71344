// Large and small magnitudes through arithmetic and the built-ins.
#version 3.7;
#macro F(L, V) #debug concat(L, " ", str(V, 0, -1), "\n") #end
F("1e10*1e10", 1e10 * 1e10)
F("1/3*3", 1 / 3 * 3)
F("sqrt(1e-10)", sqrt(1e-10))
F("exp(20)", exp(20))
F("pow(10,15)", pow(10, 15))
F("floor(-0.5)", floor(-0.5))
F("ceil(-0.5)", ceil(-0.5))
F("mod(1e10+3,7)", mod(1e10 + 3, 7))
F("abs(-0)", abs(-0))
F("0.1*3", 0.1 * 3)
F("2^52 + 1", pow(2, 52) + 1)
