// The internal functions built on POV-Ray's noise, called from the language: f_noise3d and
// functions.inc's functions of it (f_snoise3d, f_bozo, f_bumps, f_dents, f_spotted) under the
// default and each global_settings noise_generator; f_noise_generator with each reading of its
// generator number (int(n) & 3); the multifractals f_hetero_mf, f_ridge and f_ridged_mf with
// varied parameters; and f_ridged_mf's memory of its first call. Fractional, negative, far
// (1e5, 3e9), lattice and just-below-lattice points; 12 decimals.
#version 3.7;
#include "functions.inc"

#macro Show(Label, V) #debug concat(Label, " ", str(V, 0, 12), "\n") #end

#declare Points = array[12] {
  <0.3, 0.4, 0.5>, <-1.7, 2.25, -3.1>, <0.5, 0.25, 0.125>, <3, 4, 5>, <0, 0, 0>,
  <-7, 0, 12>, <1234.5, -987.25, 4096.75>, <-99999.7, 200000.125, 7.5>,
  <-0.00000000001, 0.5, 0.5>, <-2.00000000005, 1.5, -3.75>, <3e9, -0.25, 1>,
  <12.3456, -65.4321, 0.001>}

#macro P(I) vstr(3, Points[I], ",", 0, 6) #end

// A function of f_noise3d, declared before any noise_generator: it reads the setting in force
// when it is called.
#declare Doubled = function { 2 * f_noise3d(x, y, z) + f_snoise3d(x, y, z) }

#macro NoiseFamily(Label)
  #for (I, 0, dimension_size(Points, 1) - 1)
    #local V = Points[I];
    Show(concat(Label, " noise3d ", P(I)), f_noise3d(V.x, V.y, V.z))
    Show(concat(Label, " snoise3d ", P(I)), f_snoise3d(V.x, V.y, V.z))
    Show(concat(Label, " bozo ", P(I)), f_bozo(V.x, V.y, V.z))
    Show(concat(Label, " bumps ", P(I)), f_bumps(V.x, V.y, V.z))
    Show(concat(Label, " dents ", P(I)), f_dents(V.x, V.y, V.z))
    Show(concat(Label, " spotted ", P(I)), f_spotted(V.x, V.y, V.z))
    Show(concat(Label, " doubled ", P(I)), Doubled(V.x, V.y, V.z))
  #end
#end

NoiseFamily("default")

// f_noise_generator ignores the scene's setting: its own number, int(n) & 3, where 0 and 1 are
// the original noise, -1 is 3 and 5 is 1.
#for (I, 0, dimension_size(Points, 1) - 1)
  #local V = Points[I];
  #for (G, -2, 5)
    Show(concat("generator ", str(G, 0, 0), " ", P(I)), f_noise_generator(V.x, V.y, V.z, G))
  #end
  Show(concat("generator 2.9 ", P(I)), f_noise_generator(V.x, V.y, V.z, 2.9))
  Show(concat("generator 1e10 ", P(I)), f_noise_generator(V.x, V.y, V.z, 1e10))
#end

// f_hetero_mf(H, lacunarity, octaves, offset, T, noise) and
// f_ridge(lambda, octaves, omega, offset, ridge, noise), at every point.
#declare Hetero = array[8][6] {
  {0.5, 2, 6, 1, 1, 2}, {0.5, 2, 6, 1, 0, 2}, {0.8, 2.5, 4.5, 0.3, 2, 1},
  {-0.3, 1.7, 3.25, 0.5, 1, 3}, {0.25, 2.1, 1, 0.8, 1, -1}, {0.5, 0.5, 3, 1, 3.7, 0},
  {0.5, 2, 0.5, 1, 1, 2}, {1, 3, 7, 0.2, 3000000, 3}}
#declare Ridge = array[8][6] {
  {2, 6, 0.5, 0.5, 0.5, 2}, {2, 3.3, 0.5, 0.2, 0.7, 2}, {2.5, 5, 0.6, 0.1, 0.3, 1},
  {1.9, 4, 0.45, 0.5, 0.5, 3}, {3, 2.5, 0.4, 0.6, 0.2, -1}, {2, 1, 0.5, 0.5, 0.5, 2},
  {2, 0.5, 0.5, 0.5, 0.5, 5}, {2, 6, 1, 0, 1, 2}}
#for (I, 0, dimension_size(Points, 1) - 1)
  #local V = Points[I];
  #for (J, 0, 7)
    Show(concat("hetero ", str(J, 0, 0), " ", P(I)),
         f_hetero_mf(V.x, V.y, V.z, Hetero[J][0], Hetero[J][1], Hetero[J][2], Hetero[J][3],
                     Hetero[J][4], Hetero[J][5]))
    Show(concat("ridge ", str(J, 0, 0), " ", P(I)),
         f_ridge(V.x, V.y, V.z, Ridge[J][0], Ridge[J][1], Ridge[J][2], Ridge[J][3], Ridge[J][4],
                 Ridge[J][5]))
  #end
#end

// f_ridged_mf(H, lacunarity, octaves, offset, gain, noise) keeps the octave weights of its first
// call: each parameter set gets a function of its own, declared afresh.
#declare Ridged = array[7][6] {
  {0.5, 2, 6, 1, 2, 2}, {0.9, 3, 6, 1, 2, 2}, {0.7, 2.5, 4.5, 0.8, 0.5, 1},
  {1.2, 1.9, 7, 1.1, 3, 3}, {0.25, 2.2, 5, 0.9, 1.5, -1}, {0.5, 2, 1, 1, 2, 2},
  {0.5, 2, 6, 0.2, 0, 0}}
#for (J, 0, 6)
  #declare Fresh = function { internal(59) }
  #for (I, 0, dimension_size(Points, 1) - 1)
    #local V = Points[I];
    Show(concat("ridged ", str(J, 0, 0), " ", P(I)),
         Fresh(V.x, V.y, V.z, Ridged[J][0], Ridged[J][1], Ridged[J][2], Ridged[J][3],
               Ridged[J][4], Ridged[J][5]))
  #end
  #undef Fresh
#end

// functions.inc's own f_ridged_mf: its first call (H 0.5, lacunarity 2, 6 octaves) fixes the
// weights for every later call, through a wrapper or a copy too. (More octaves than the first
// call had would read past POV-Ray's table: not shown, as what it finds there is undefined.)
#declare V = Points[1];
#declare Wrapped = function { f_ridged_mf(x, y, z, 0.9, 3, 6, 1, 2, 2) }
#declare Copy = f_ridged_mf;
Show("first call", f_ridged_mf(V.x, V.y, V.z, 0.5, 2, 6, 1, 2, 2))
Show("H 0.9, lacunarity 3", f_ridged_mf(V.x, V.y, V.z, 0.9, 3, 6, 1, 2, 2))
Show("wrapped", Wrapped(V.x, V.y, V.z))
Show("copy", Copy(V.x, V.y, V.z, 1.5, 2, 4, 1, 2, 3))
Show("fewer octaves", f_ridged_mf(V.x, V.y, V.z, 0.5, 2, 3, 1, 2, 2))
Show("as many", f_ridged_mf(V.x, V.y, V.z, 0.5, 2, 7, 1, 2, 2))

// The scene's noise_generator, each in turn, for f_noise3d and the functions of it.
#for (G, 1, 3)
  global_settings { noise_generator G }
  NoiseFamily(concat("noise_generator ", str(G, 0, 0)))
#end
// A number POV-Ray truncates (2.5 is 2).
global_settings { noise_generator 2.5 }
NoiseFamily("noise_generator 2.5")
