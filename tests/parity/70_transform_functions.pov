// Transform functions, function { transform { ... } }, as transforms.inc's vtransform uses them.
#include "transforms.inc"
#declare T = transform { rotate 90*z translate <1,2,3> }
#declare P = vtransform(<1,0,0>, T);
#debug concat(vstr(3, P, ",", 0, 4), "\n")
#declare Q = vinv_transform(P, T);
#debug concat(vstr(3, Q, ",", 0, 4), "\n")
#declare F = function { transform { scale 2 } }
#declare R = F(1, 2, 3);
#debug concat(vstr(3, R, ",", 0, 4), "\n")
