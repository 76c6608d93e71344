// Used by 63_include_reentry.pov: recurses three levels, then only the guarded part runs once.
#declare ReentryLevel = ReentryLevel + 1;
#local Mine = ReentryLevel;
#if (ReentryLevel < 3)
  #include "parity_reentry.inc"
#end
#debug concat("level ", str(Mine, 0, 0), " of ", str(ReentryLevel, 0, 0), "\n")
#ifndef (REENTRY_GUARD)
  #declare REENTRY_GUARD = 1;
  #declare ReentryGuardRuns = 1;
  #include "parity_reentry.inc"
#else
  #declare ReentryGuardRuns = ReentryGuardRuns + 0;
#end
