// cycle_b.fxh -- helper for include_cycle.fx: includes cycle_a.fxh back (no include guard).
#include "cycle_a.fxh"
float CycleB = 2.0;
