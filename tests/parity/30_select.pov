// select(A, B, C) and select(A, B, C, D).
#version 3.7;
#macro Show(L, F) #debug concat(L, " ", str(F, 0, 1), "\n") #end
Show("select(-1,10,20)", select(-1, 10, 20))
Show("select(0,10,20)", select(0, 10, 20))
Show("select(1,10,20)", select(1, 10, 20))
Show("select(-1,10,20,30)", select(-1, 10, 20, 30))
Show("select(0,10,20,30)", select(0, 10, 20, 30))
Show("select(1,10,20,30)", select(1, 10, 20, 30))
Show("select(-0.001,1,2)", select(-0.001, 1, 2))
#for (I, -2, 2)
  #debug concat(str(select(I, -1, 0, 1), 0, 0), " ")
#end
#debug "\n"
