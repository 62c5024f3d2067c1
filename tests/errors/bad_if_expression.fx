// EXPECT: X1508
// '#if 1 +' ends in the middle of an expression
#if 1 +
float Gain = 1.0;
#endif

float4 PS() : COLOR0 { return 1; }
