// Functions as macro arguments: by name, and anonymous function (x) { ... } and function { ... }.
#macro Apply(F, X) #debug concat(str(F(X), 0, 3), "\n") #end
#declare Sq = function (x) { x * x }
Apply(Sq, 3)
Apply(function (x) { x + 1 }, 3)
#macro Apply3(F) #debug concat(str(F(1, 2, 3), 0, 3), "\n") #end
Apply3(function { x * 100 + y * 10 + z })
#macro Twice(F, X) F(F(X)) #end
#declare R = Twice(Sq, 3);
#debug concat(str(R, 0, 0), "\n")
