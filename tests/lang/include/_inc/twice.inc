#declare TwiceCount = TwiceCount + 1;
