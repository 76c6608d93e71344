// Macro parameters of every value type, and expressions as arguments.
#version 3.7;
#macro Describe(F, V, S, A)
  #debug concat("float ", str(F, 0, 2), "; vector ", vstr(3, V, " ", 0, 1), "; string ", S,
                "; array of ", str(dimension_size(A, 1), 0, 0), "\n")
#end
#declare Arr = array[3] {1, 2, 3};
Describe(1.5, <1, 2, 3>, "s", Arr)
Describe(2 * pi, x + y, concat("a", "b"), Arr)
Describe(Arr[2], <Arr[0], Arr[1], Arr[2]> * 2, str(Arr[1], 0, 0), Arr)
#macro Apply(N) #local Result = N * N; Result #end
#declare Total = Apply(3) + Apply(4);
#debug concat(str(Total, 0, 0), "\n")
#declare Twice = Apply(Apply(2));
#debug concat(str(Twice, 0, 0), "\n")
