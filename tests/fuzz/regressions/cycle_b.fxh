#include "cycle_a.fxh"
float cyc_b;
