translate <1, 2, 3>
