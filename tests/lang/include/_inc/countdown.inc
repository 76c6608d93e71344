// Re-includes itself until the counter reaches 5; each level prints after its inner ones.
#declare Level = Level + 1;
#local Mine = Level;
#if (Level < 5) #include "countdown.inc" #end
#debug concat("level ", str(Mine, 0, 0), " of ", str(Level, 0, 0), "\n")
