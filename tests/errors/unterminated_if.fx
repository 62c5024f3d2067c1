// EXPECT: X1509
// an #ifdef without its #endif
#define USE_FOG

#ifdef USE_FOG
float FogDensity = 0.1;

float4 PS() : COLOR0 { return FogDensity; }
