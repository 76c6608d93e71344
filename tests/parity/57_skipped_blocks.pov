// Text in a branch not taken is skipped, the way POV-Ray skips it: newer syntax guarded by a
// version test must not stop an older reader.
#version 3.7;
#if (version >= 3.8)
  #declare D = dictionary { .Key: 1 };
  #undefined_directive_is_never_read
  future_keyword { 1, 2, 3 }
#else
  #debug "3.7 branch\n"
#end
#ifdef (NoSuchThing)
  #declare Broken = (((;
#end
#switch (1)
  #case (2)
    this is not a statement at all
  #break
  #case (1)
    #debug "case 1\n"
  #break
#end
#declare I = 0;
#while (I < 0)
  #also_unknown
#end
#debug "done\n"
