// Macros calling macros defined later, macros redefined, and macros in loops.
#version 3.7;
#macro First(N) Second(N) + 1 #end
#macro Second(N) (N * 10) #end
#debug concat(str(First(4), 0, 0), "\n")
#macro Second(N) (N * 100) #end
#debug concat(str(First(4), 0, 0), "\n")
#macro Line(I) #debug concat("line ", str(I, 0, 0), "\n") #end
#for (K, 1, 3) Line(K) #end
#macro Max3(A, B, C) max(A, max(B, C)) #end
#debug concat(str(Max3(3, 9, 4), 0, 0), "\n")
#macro Compose(X) Second(Second(X)) #end
#debug concat(str(Compose(2), 0, 0), "\n")
