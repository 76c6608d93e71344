// nsc_colors.inc: named colours for nsc scenes, in the spirit of POV-Ray's colors.inc.
//
// Values are linear rgb, meant for scenes with global_settings { assumed_gamma 1.0 } (the
// nsc examples). The names are nsc's own, prefixed C_ so that they never collide with
// POV-Ray's colors.inc when both are included.
#ifndef (NSC_Colors_Inc)
#declare NSC_Colors_Inc = 1;

#declare C_White      = rgb <1, 1, 1>;
#declare C_Black      = rgb <0, 0, 0>;
#declare C_Gray10     = rgb 0.10;
#declare C_Gray25     = rgb 0.25;
#declare C_Gray50     = rgb 0.50;
#declare C_Gray75     = rgb 0.75;
#declare C_Gray90     = rgb 0.90;
#declare C_Red        = rgb <0.80, 0.08, 0.06>;
#declare C_Green      = rgb <0.10, 0.55, 0.15>;
#declare C_Blue       = rgb <0.08, 0.20, 0.75>;
#declare C_Yellow     = rgb <0.90, 0.75, 0.10>;
#declare C_Orange     = rgb <0.90, 0.35, 0.05>;
#declare C_Cyan       = rgb <0.10, 0.65, 0.75>;
#declare C_Magenta    = rgb <0.70, 0.10, 0.60>;
#declare C_Brown      = rgb <0.35, 0.17, 0.07>;
#declare C_Cream      = rgb <0.90, 0.85, 0.70>;
#declare C_Sky        = rgb <0.55, 0.65, 0.80>;
#declare C_Porcelain  = rgb <0.88, 0.88, 0.85>;
#declare C_Terracotta = rgb <0.62, 0.22, 0.12>;
// Metals: base colours for finish { metallic } (see nsc_finishes.inc).
#declare C_Gold       = rgb <1.00, 0.71, 0.29>;
#declare C_Silver     = rgb <0.95, 0.93, 0.88>;
#declare C_Copper     = rgb <0.95, 0.64, 0.54>;
#declare C_Brass      = rgb <0.91, 0.78, 0.42>;
#declare C_Steel      = rgb <0.56, 0.57, 0.58>;
#declare C_Aluminium  = rgb <0.91, 0.92, 0.92>;

#end
