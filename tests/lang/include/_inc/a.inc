#declare FromA = 42;
