// Directives where a value is expected: POV-Ray's tokenizer runs them in place, so a
// conditional, a loop or a declaration may stand inside vectors, parentheses and argument
// lists.
#version 3.7;
#declare B = 1;
#declare N = 0;
#macro Half(X) X/2 #end
#macro Show(Label, V) #debug concat(Label, " = ", str(V, 0, 2), "\n") #end
#macro ShowV(Label, V) #debug concat(Label, " = <", vstr(5, V, ", ", 0, 1), ">\n") #end

ShowV("if in a vector", <1, #if (B) 2 #else 3 #end, 4>)
ShowV("two components from a branch", <#if (!B) 7, 8 #else 5, 6 #end, 9>)
ShowV("components from a loop", <#for (Q, 1, 3) Q, #end 0>)
ShowV("declare among components", <1, #declare W = 3; W, 2>)
Show("W after the vector", W)
Show("if in a sum", (1 + #if (B) 2 #else 3 #end))
Show("if before an operator", (#if (B) 2 #end + 3))
Show("precedence after the directive", (2 + #if (B) 3 #end * 4))
Show("ifdef in parentheses", (10 - #ifdef (B) 3 #else 4 #end))
Show("ifndef in parentheses", (10 - #ifndef (B) 3 #else 4 #end))
Show("elseif chain", (#if (N = 1) 1 #elseif (N = 0) 2 #else 3 #end))
Show("switch in parentheses", (3 * #switch (B) #case (1) 10 #break #else 20 #end))
Show("if in a function argument", max(1, #if (B) 5 #else 0 #end, 2))
Show("local inside a branch", (#if (B) #local T = 4; T #else 0 #end))
Show("if inside ?:", (B ? #if (B) 2 #else 3 #end : 7))
Show("parenthesised if as macro argument", Half((#if (B) 4 #else 8 #end)))
Show("local as macro argument", (1 + Half(#local Z = 4; Z)))
Show("debug inside an expression", (#debug "(message) " 3))
#declare R = 1;
#declare R = R + (#while (R < 5) #declare R = R + 1; #end 0);
Show("loop inside parentheses", R)
#declare S = #local Y = 5; Y + 1;
Show("local before a declared value", S)
#declare Ball = sphere { 0, #if (B) 1 #else 2 #end }
#declare Moved = sphere { <0, #if (B) 1 #else 2 #end, 0>, 1 translate <#if (B) 1 #else 0 #end, 0, 0> }
#debug "objects declared\n"
