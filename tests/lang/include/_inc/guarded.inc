// Included several times and including itself: the #ifndef guard makes the body run once,
// as in POV-Ray (which has no include-cycle check, only its depth limit).
#ifndef (GUARDED_INC)
  #declare GUARDED_INC = 1;
  #declare GuardedRuns = GuardedRuns + 1;
  #include "guarded.inc"
#end
