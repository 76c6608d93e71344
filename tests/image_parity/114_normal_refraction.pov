// Tilted normals on glass and a mirror: refraction about the tilted normal (reversed where it
// faces away from the ray, as POV-Ray does), reflection with POV-Ray's fix for rays the tilt
// sends below the surface, and a hexagon of three normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> }
  normal { hexagon normal { bumps 0.5 scale 0.1 } normal { ripples 0.5 }
           normal { dents 2 scale 0.2 } scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.3 } normal { waves 0.5 turbulence 0.3 scale 0.3 }
  finish { phong 0.5 reflection 0.4 } }
sphere { <1.5, 0.5, -1>, 0.5 pigment { rgbf <1, 1, 1, 0.9> } normal { bumps 0.5 scale 0.1 }
  interior { ior 1.5 } }
