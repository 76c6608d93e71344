// #if branches that open a block the macro closes later (shapes.inc's HFCreate_ does this):
// POV-Ray replays the macro's tokens; nsc splices the branches at each call.
#macro Wrap(Boxed, R)
  #if (Boxed)
    union { box { -R, R }
  #else
    union { sphere { 0, R }
  #end
    sphere { 0, R / 2 }
  }
#end
#declare A = Wrap(true, 1)
#declare B = Wrap(false, 2)
#debug concat(vstr(3, max_extent(A), ",", 0, 0), " ", vstr(3, max_extent(B), ",", 0, 0), "\n")
#macro Nested(P, Q)
  #if (P)
    union { box { 0, <1, 1, 1> }
  #elseif (Q)
    union { box { 0, <2, 1, 1> }
  #else
    union { box { 0, <3, 1, 1> }
  #end
  #local I = 0;
  #while (I < 2)
    #if (I = 0) sphere { <0, 5, 0>, 1 } #else sphere { <0, 0, 6>, 1 } #end
    #local I = I + 1;
  #end
  #ifdef (Extra) box { 0, Extra } #end
  }
#end
#macro Show(O) #debug concat(vstr(3, max_extent(O), ",", 0, 0), "\n") #end
Show(Nested(1, 0))
Show(Nested(0, 1))
Show(Nested(0, 0))
#declare Extra = <10, 1, 1>;
Show(Nested(0, 0))
