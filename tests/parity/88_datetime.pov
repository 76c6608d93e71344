// now and datetime(T, FORMAT): days since 2000-01-01 00:00:00 UTC, formatted by strftime (to the
// nearest second).
#declare D = datetime(now, "%Y-%m");
#debug concat(D, "\n")
#declare N = now;
#debug concat(str((N > 9000), 0, 0), " ", datetime(0), " ", datetime(1.5, "%H:%M"), " ", datetime(-365.25, "%A %d %B %Y %j"), " ", datetime(9131.999, "%c"), "\n")
