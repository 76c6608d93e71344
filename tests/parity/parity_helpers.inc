// Included by 51_include.pov: declarations and a macro visible to the includer.
#declare IncludedValue = 42;
#macro IncludedTwice(N) (2 * N) #end
#debug "inside the include\n"
