// a broken include
#declare X = Nope;
