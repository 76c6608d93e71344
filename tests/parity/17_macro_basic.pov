// Macros returning values, with default-free parameters and nested calls.
#version 3.7;
#macro Square(X) (X * X) #end
#macro Add(A, B) (A + B) #end
#macro Hyp(A, B) sqrt(Square(A) + Square(B)) #end
#debug concat(str(Square(7), 0, 0), "\n")
#debug concat(str(Add(2, 3) * 2, 0, 0), "\n")
#debug concat(str(Hyp(3, 4), 0, 3), "\n")
#debug concat(str(Square(Add(1, 2)), 0, 0), "\n")
#macro Vec(A) <A, 2 * A, 3 * A> #end
#debug concat(vstr(3, Vec(2), ",", 0, 0), "\n")
#macro Greet(Name) concat("hi ", Name) #end
#debug concat(Greet("bob"), "\n")
#macro Say(Text) #debug concat(Text, "\n") #end
Say("direct")
Say(concat("con", "cat"))
#macro NoArgs() 42 #end
#debug concat(str(NoArgs(), 0, 0), "\n")
