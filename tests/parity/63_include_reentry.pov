// An include file may include itself: a counter or an #ifndef guard stops the recursion, and
// #local values belong to each inclusion.
#version 3.7;
#declare ReentryLevel = 0;
#include "parity_reentry.inc"
#include "parity_reentry.inc"
#debug concat("guarded body ran ", str(ReentryGuardRuns, 0, 0), " time(s)\n")
