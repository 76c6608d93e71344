// superellipsoid { <e, n> }: trace() at random rays for exponents from a near-box to a star
// (POV-Ray's value, box and root finding), its normals, inside(), under a transform.
#version 3.7;
#declare S = seed(9);
#macro Probe(E, N)
  #local O = superellipsoid { <E, N> scale <1, 0.8, 1.2> rotate <10, 20, 30> };
  #local I = 0;
  #while (I < 12)
    #local D = <rand(S) - 0.5, rand(S) - 0.5, rand(S) - 0.5>;
    #local P = -4 * vnormalize(D) + <0.6 * rand(S) - 0.3, 0.6 * rand(S) - 0.3, 0.6 * rand(S) - 0.3>;
    #local Nrm = <0, 0, 0>;
    #local Q = trace(O, P, D, Nrm);
    #debug concat(str(E, 0, 2), " ", str(N, 0, 2), " ", vstr(3, Q, ",", 0, 6), " ", vstr(3, Nrm, ",", 0, 4), " ",
                  str(inside(O, <rand(S) - 0.5, rand(S) - 0.5, rand(S) - 0.5> * 1.6), 0, 0), "\n")
    #local I = I + 1;
  #end
#end
Probe(1, 1)
Probe(0.25, 0.25)
Probe(1, 0.2)
Probe(0.2, 1)
Probe(2, 2)
Probe(2.5, 3)
