// Each level includes itself once more, up to DeepMax levels.
#declare DeepLevel = DeepLevel + 1;
#if (DeepLevel < DeepMax) #include "deep.inc" #end
