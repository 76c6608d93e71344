// Recursive macros: factorial, Fibonacci, and recursion with side effects.
#version 3.7;
#macro Fact(N)
  #if (N <= 1)
    1
  #else
    N * Fact(N - 1)
  #end
#end
#for (I, 0, 10)
  #debug concat(str(I, 0, 0), "! = ", str(Fact(I), 0, 0), "\n")
#end
#macro Fib(N)
  #if (N < 2)
    N
  #else
    (Fib(N - 1) + Fib(N - 2))
  #end
#end
#debug concat("fib(15) = ", str(Fib(15), 0, 0), "\n")
#macro Count(N)
  #if (N > 0)
    #debug concat(str(N, 0, 0), " ")
    Count(N - 1)
  #else
    #debug "liftoff\n"
  #end
#end
Count(5)
#declare Depth = 0;
#macro Deep(N)
  #declare Depth = max(Depth, N);
  #if (N < 50) Deep(N + 1) #end
#end
Deep(1)
#debug concat("depth ", str(Depth, 0, 0), "\n")
