// Mutual and tail recursion: gcd, power by halving, triangular numbers.
#version 3.7;
#macro Gcd(A, B)
  #if (B = 0)
    A
  #else
    Gcd(B, mod(A, B))
  #end
#end
#debug concat(str(Gcd(1071, 462), 0, 0), " ", str(Gcd(17, 5), 0, 0), " ", str(Gcd(0, 9), 0, 0), "\n")
#macro Pow(B, E)
  #if (E = 0)
    1
  #elseif (mod(E, 2) = 0)
    (Pow(B, E / 2) * Pow(B, E / 2))
  #else
    (B * Pow(B, E - 1))
  #end
#end
#debug concat(str(Pow(3, 13), 0, 0), " ", str(Pow(2, 30), 0, 0), "\n")
#macro IsEven(N) #if (N = 0) 1 #else IsOdd(N - 1) #end #end
#macro IsOdd(N) #if (N = 0) 0 #else IsEven(N - 1) #end #end
#debug concat(str(IsEven(10), 0, 0), str(IsOdd(7), 0, 0), str(IsEven(7), 0, 0), "\n")
#macro Tri(N)
  #if (N = 0)
    0
  #else
    (N + Tri(N - 1))
  #end
#end
#debug concat(str(Tri(40), 0, 0), "\n")
