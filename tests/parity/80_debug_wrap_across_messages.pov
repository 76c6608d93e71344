// #debug wraps the console line at its last space past column 60, whichever #debug wrote it.
#debug "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
#debug " bbbbbbbbbbbbbb\n"
#debug "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa "
#debug "bbbbbbbbbbbbbb\n"
#debug "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa b"
#debug "bbbbbbbbbbbbbb\n"
#debug "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
#debug "aaaaaaaa bbbbbbbbbbbbbbb\n"
