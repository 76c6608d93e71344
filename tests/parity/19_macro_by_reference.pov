// Parameters that are identifiers are passed by reference: #declare on the parameter changes
// the caller's variable; expressions are passed by value.
#version 3.7;
#macro Inc(V) #declare V = V + 1; #end
#declare A = 1;
Inc(A)
Inc(A)
#debug concat("A = ", str(A, 0, 0), "\n")
#macro Swap(P, Q)
  #local T = P;
  #declare P = Q;
  #declare Q = T;
#end
#declare L = 3;
#declare R = 8;
Swap(L, R)
#debug concat("L = ", str(L, 0, 0), " R = ", str(R, 0, 0), "\n")
#macro SetTo(V, N) #declare V = N; #end
#declare S = "old";
SetTo(S, "new")
#debug concat("S = ", S, "\n")
#declare B = 5;
Inc((B))
#debug concat("B = ", str(B, 0, 0), "\n")
#macro LocalChange(V) #local V = V * 10; #debug concat("local V ", str(V, 0, 0), "\n") #end
#declare C = 2;
LocalChange(C)
#debug concat("C = ", str(C, 0, 0), "\n")
