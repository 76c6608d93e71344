// strcmp and string identity.
#version 3.7;
#macro Sign(F) (F < 0 ? -1 : (F > 0 ? 1 : 0)) #end
#debug concat(str(Sign(strcmp("abc", "abd")), 0, 0), "\n")
#debug concat(str(Sign(strcmp("abd", "abc")), 0, 0), "\n")
#debug concat(str(Sign(strcmp("abc", "abc")), 0, 0), "\n")
#debug concat(str(Sign(strcmp("", "a")), 0, 0), "\n")
#debug concat(str(Sign(strcmp("B", "a")), 0, 0), "\n")
#declare S = concat("ab", "c");
#if (strcmp(S, "abc") = 0) #debug "equal\n" #end
