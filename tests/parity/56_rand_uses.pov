// rand() driving a loop: dice histogram and shuffled picks, reproducible from the seed.
#version 3.7;
#declare S = seed(2024);
#declare H = array[6] {0, 0, 0, 0, 0, 0};
#for (I, 1, 600)
  #declare D = floor(rand(S) * 6);
  #declare H[D] = H[D] + 1;
#end
#for (I, 0, 5)
  #debug concat(str(I + 1, 0, 0), ":", str(H[I], 0, 0), " ")
#end
#debug "\n"
#declare S2 = seed(7);
#declare Deck = array[8] {"a", "b", "c", "d", "e", "f", "g", "h"};
#for (I, 7, 1, -1)
  #declare J = floor(rand(S2) * (I + 1));
  #declare T = Deck[I];
  #declare Deck[I] = Deck[J];
  #declare Deck[J] = T;
#end
#for (I, 0, 7) #debug Deck[I] #end
#debug "\n"
#declare A = seed(1);
#declare B = seed(1);
#declare X1 = rand(A);
#declare X2 = rand(A);
#declare Y1 = rand(B);
#debug concat(str((X1 = Y1), 0, 0), str((X1 = X2), 0, 0), "\n")
