// cycle_a.fxh -- helper for include_cycle.fx: includes cycle_b.fxh, which includes this file.
#include "cycle_b.fxh"
float CycleA = 1.0;
