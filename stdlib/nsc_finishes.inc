// nsc_finishes.inc: named finishes in the spirit of POV-Ray's finish.inc, using only the
// finish keywords nsc renders (ambient diffuse brilliance phong phong_size specular roughness
// reflection metallic). Prefixed F_ so they never collide with POV-Ray's include files.
#ifndef (NSC_Finishes_Inc)
#declare NSC_Finishes_Inc = 1;

#declare F_Matte     = finish { ambient 0.05 diffuse 0.85 }
#declare F_Dull      = finish { ambient 0.05 diffuse 0.75 specular 0.1 roughness 0.1 }
#declare F_Satin     = finish { ambient 0.05 diffuse 0.7 phong 0.3 phong_size 20 }
#declare F_Glossy    = finish { ambient 0.05 diffuse 0.7 phong 0.6 phong_size 80 reflection 0.05 }
#declare F_Porcelain = finish { ambient 0.05 diffuse 0.7 phong 0.8 phong_size 120 reflection 0.1 }
#declare F_Plastic   = finish { ambient 0.05 diffuse 0.65 specular 0.5 roughness 0.02 }
#declare F_Mirror    = finish { ambient 0 diffuse 0 reflection 1 }
// Metals: the highlight and the reflection take the surface colour (metallic).
#declare F_Metal     = finish { ambient 0.03 diffuse 0.3 specular 0.8 roughness 0.01
                                reflection 0.5 metallic 1 brilliance 2 }
#declare F_Brushed   = finish { ambient 0.03 diffuse 0.45 specular 0.5 roughness 0.06
                                reflection 0.2 metallic 1 brilliance 1.5 }
#declare F_Chrome    = finish { ambient 0.02 diffuse 0.15 specular 0.9 roughness 0.005
                                reflection 0.8 metallic 1 }

#end
