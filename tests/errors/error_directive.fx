// EXPECT: X1501
// an #error directive in an active #if branch
#define QUALITY 0

#if QUALITY < 1
#error "QUALITY must be at least 1"
#endif

float4 PS() : COLOR0 { return 1; }
