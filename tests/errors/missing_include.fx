// EXPECT: X1507
// the included file does not exist
#include "no_such_header.fxh"

float4 PS() : COLOR0 { return 1; }
