// EXPECT: X1505
// include/cycle_a.fxh and include/cycle_b.fxh include each other (no guards)
#include "include/cycle_a.fxh"

float4 PS() : COLOR0 { return 1; }
