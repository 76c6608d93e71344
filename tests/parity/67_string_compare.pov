// String comparisons: byte order, case-sensitive, as strcmp (POV-Ray 3.7).
#if ("A" = "a") #debug "ci\n" #else #debug "cs\n" #end
#if ("ab" < "b") #debug "lt1\n" #end
#if ("b" <= "b") #debug "le\n" #end
#if ("" != "x") #debug "ne\n" #end
#if ("Z" < "a") #debug "Zlta\n" #else #debug "Zgea\n" #end
#if (("a" = "a") & ("x" > "w")) #debug "and\n" #end
#declare S = "path/file.inc";
#if (substr(S, 1, 4) = "path") #debug "prefix\n" #end
#if (S != "") #debug "nonempty\n" #end
