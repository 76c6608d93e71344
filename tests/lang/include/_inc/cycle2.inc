#include "cycle1.inc"
