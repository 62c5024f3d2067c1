#include "cycle_b.fxh"
float cyc_a;
