// rand() sequences from seed(): two streams with the same seed agree.
#version 3.7;
#declare R1 = seed(42);
#for (I, 1, 10)
  #debug concat(str(rand(R1), 0, 10), "\n")
#end
#declare R2 = seed(0);
#declare R3 = seed(0);
#declare Same = 1;
#for (I, 1, 100)
  #if (rand(R2) != rand(R3)) #declare Same = 0; #end
#end
#debug concat("same ", str(Same, 0, 0), "\n")
#declare R4 = seed(12345);
#declare Sum = 0;
#for (I, 1, 1000)
  #declare Sum = Sum + rand(R4);
#end
#debug concat("sum ", str(Sum, 0, 8), "\n")
#declare R5 = seed(-7);
#debug concat(str(rand(R5), 0, 10), " ", str(rand(R5), 0, 10), "\n")
#declare R6 = seed(3.7);
#debug concat(str(rand(R6), 0, 10), "\n")
