// #include of a file beside the scene; its declarations and macros are visible afterwards.
#version 3.7;
#debug "before\n"
#include "parity_helpers.inc"
#debug concat("value ", str(IncludedValue, 0, 0), " twice ", str(IncludedTwice(21), 0, 0), "\n")
#ifndef (IncludedValue) #debug "wrong\n" #end
