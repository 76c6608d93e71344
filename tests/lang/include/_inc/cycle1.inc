#include "cycle2.inc"
