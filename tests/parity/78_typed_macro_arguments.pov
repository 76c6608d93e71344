// Commas between macro arguments are optional, and POV-Ray ends an argument where its value's
// type ends: after an object, `-y` starts the next argument (incdemo/shapes.pov writes
// `Align_Object(Center_Object(O, x) -y, <0, 0, 0>)`). Between numbers it stays a subtraction.
#macro Ball() sphere { 0, 1 } #end
#macro Two(O, V) #debug concat(vstr(3, V, ",", 0, 0), "\n") #end
#macro Num() 5 #end
#macro One(A) #debug concat(str(A, 0, 0), "\n") #end
Two(Ball() -y)
Two(Ball() + <1, 2, 3>)
One(Num() -1)
