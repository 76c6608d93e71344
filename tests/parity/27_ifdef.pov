// #ifdef / #ifndef / #undef and defined().
#version 3.7;
#declare A = 1;
#ifdef (A)
  #debug "A defined\n"
#end
#ifndef (B)
  #debug "B not defined\n"
#end
#ifdef (B)
  #debug "wrong\n"
#else
  #debug "B else branch\n"
#end
#undef A
#ifdef (A)
  #debug "wrong\n"
#else
  #debug "A undefined now\n"
#end
#debug concat("defined(A)=", str(defined(A), 0, 0), "\n")
#declare B = "s";
#debug concat("defined(B)=", str(defined(B), 0, 0), "\n")
#if (defined(B) & !defined(A))
  #debug "logic ok\n"
#end
#macro M()
  #local L = 1;
  #ifdef (L) #debug "local visible\n" #end
#end
M()
#ifndef (L) #debug "local gone\n" #end
#declare A = 2;
#ifdef (A) #debug concat("redeclared A=", str(A, 0, 0), "\n") #end
#ifndef (A)
  #debug "wrong\n"
#else
  #debug "ifndef else\n"
#end
