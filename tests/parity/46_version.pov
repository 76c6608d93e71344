// #version and the version keyword.
#version 3.7;
#debug concat(str(version, 0, 2), "\n")
#version 3.6;
#debug concat(str(version, 0, 2), "\n")
#version 3.7;
#debug concat(str(version, 0, 2), "\n")
