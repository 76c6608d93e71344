// #for evaluates its bounds once; #while re-evaluates its condition every time.
#version 3.7;
#declare End = 3;
#for (I, 1, End)
  #declare End = 10;
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#declare Limit = 3;
#declare K = 0;
#while (K < Limit)
  #declare K = K + 1;
  #if (K = 2) #declare Limit = 5; #end
  #debug concat(str(K, 0, 0), " ")
#end
#debug "\n"
#for (I, 1, 4)
  #declare Sq = I * I;
#end
#debug concat("last square ", str(Sq, 0, 0), "\n")
