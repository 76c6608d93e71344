#declare A = 1;
}
