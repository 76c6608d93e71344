#local HiddenLocal = 1;
#declare Visible = HiddenLocal + 1;
