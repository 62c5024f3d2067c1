// EXPECT: X1509
// an #endif with no #if
float4 PS() : COLOR0 { return 1; }
#endif
