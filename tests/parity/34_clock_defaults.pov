// Animation values when no animation options are given.
#version 3.7;
#debug concat("clock ", str(clock, 0, 3), "\n")
#debug concat("clock_delta ", str(clock_delta, 0, 3), "\n")
#debug concat("frame_number ", str(frame_number, 0, 0), "\n")
#debug concat("initial_frame ", str(initial_frame, 0, 0), "\n")
#debug concat("final_frame ", str(final_frame, 0, 0), "\n")
#debug concat("initial_clock ", str(initial_clock, 0, 3), "\n")
#debug concat("final_clock ", str(final_clock, 0, 3), "\n")
#debug concat("clock_on ", str(clock_on, 0, 0), "\n")
#debug concat("image ", str(image_width, 0, 0), "x", str(image_height, 0, 0), "\n")
