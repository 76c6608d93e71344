// chr, substr, strupr, strlwr, asc, val.
#version 3.7;
#debug concat(chr(65), chr(66), chr(67), "\n")
#debug concat(chr(97 + 2), "\n")
#declare S = "abcdefgh";
#debug concat(substr(S, 1, 3), "|", substr(S, 4, 2), "|", substr(S, 8, 1), "\n")
#debug concat(substr(S, 3, 0), "|\n")
#debug concat(strupr("MiXeD case 123"), "\n")
#debug concat(strlwr("MiXeD CASE 123"), "\n")
#debug concat(str(asc("A"), 0, 0), " ", str(asc("abc"), 0, 0), "\n")
#debug concat(str(val("3.25") * 2, 0, 2), " ", str(val("-17"), 0, 0), "\n")
#declare I = 0;
#declare Out = "";
#while (I < strlen(S))
  #declare Out = concat(substr(S, strlen(S) - I, 1), Out);
  #declare Out = concat(Out, "");
  #declare I = I + 1;
#end
#debug concat(Out, "\n")
#declare Rev = "";
#for (K, strlen(S), 1, -1)
  #declare Rev = concat(Rev, substr(S, K, 1));
#end
#debug concat(Rev, "\n")
