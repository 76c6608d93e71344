// vturbulence(Lambda, Omega, Octaves, A): POV-Ray's vector turbulence, to 15 decimals, at
// fractional, negative, large (1e5) and integer lattice points, octaves 1 to 6 and beyond,
// several Lambda and Omega (2.1 and 0.45 are not floats, as POV-Ray stores them), under each
// noise_generator (which vturbulence does not use), and the ways POV-Ray reads its arguments.
#version 3.7;
#macro Show(Label, V) #debug concat(Label, " ", vstr(3, V, " ", 0, 15), "\n") #end

#declare Points = array[12] {
  <0.5, 0.25, 0.125>, <-1.3, 2.7, -0.4>, <0.1, 0.2, 0.3>, <-3.75, -0.5, -12.625>,
  <3, 4, 5>, <0, 0, 0>, <-7, 0, 12>, <-1, -2, -3>,
  <100000.5, -99999.25, 12345.75>, <-123456.789, 98765.4321, 54321.5>,
  <-0.00000000001, 0.5, 0.5>, <-2.00000000005, 1.5, -3.75>}

#macro AllOctaves(Lambda, Omega)
  #for (I, 0, dimension_size(Points, 1) - 1)
    #for (Octaves, 1, 6)
      Show(concat(str(Lambda, 0, 2), " ", str(Omega, 0, 2), " ", str(Octaves, 0, 0), " ",
                  vstr(3, Points[I], ",", 0, 11)),
           vturbulence(Lambda, Omega, Octaves, Points[I]))
    #end
  #end
#end

AllOctaves(2, 0.5)
AllOctaves(2.1, 0.45)
AllOctaves(3, 0.7)
AllOctaves(0.5, 1.5)

// Octaves is truncated and held to 1..10; 1e10 is beyond int, which POV-Ray's cast (on
// x86-64) turns into INT_MIN, so one octave.
#declare P = <1.25, -0.75, 2.5>;
#for (Octaves, -2, 12)
  Show(concat("octaves ", str(Octaves, 0, 0)), vturbulence(2, 0.5, Octaves, P))
#end
Show("octaves 4.9", vturbulence(2, 0.5, 4.9, P))
Show("octaves 1e10", vturbulence(2, 0.5, 1e10, P))
Show("lambda 0", vturbulence(0, 0.5, 4, P))
Show("omega 0", vturbulence(2, 0, 4, P))
Show("omega -1", vturbulence(2, -1, 4, P))

// The arguments: commas may be left out and one may trail; a float is promoted to a vector,
// a two-component vector padded with 0; expressions anywhere.
Show("no commas", vturbulence(2 0.5 6 <0.5, 0.25, 0.125>))
Show("trailing comma", vturbulence(2, 0.5, 6, <0.5, 0.25, 0.125>,))
Show("float point", vturbulence(2, 0.5, 3, 1.5))
Show("2-vector point", vturbulence(2, 0.5, 3, <1.5, -2.5>))
#declare Lam = 1.5;
Show("expressions", vturbulence(Lam * 2, 1 / 3, 2 + 1.5, P * 2 - <0, 1, 0>))

// Its value in expressions, as scenes use it.
#declare T = vturbulence(2, 0.5, 6, <-1.5, 0, 0.75>);
#debug concat("components ", str(T.x, 0, 15), " ", str(T.y, 0, 15), " ", str(T.z, 0, 15), "\n")
#debug concat("length ", str(vlength(T), 0, 15), "\n")
Show("scaled", vturbulence(2, 0.5, 6, <-1.5, 0, 0.75>) * 0.5 + <1, 1, 1>)

// The same values whatever the scene's noise_generator.
#for (G, 1, 3)
  global_settings { noise_generator G }
  Show(concat("noise_generator ", str(G, 0, 0)), vturbulence(2, 0.5, 6, <0.5, 0.25, 0.125>))
  Show(concat("noise_generator ", str(G, 0, 0)), vturbulence(2.1, 0.45, 3, <-7, 0, 12>))
#end
