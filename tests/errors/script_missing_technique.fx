// EXPECT: FX2003
// the global Script selects a technique 'Lighting' that does not exist
float Script : STANDARDSGLOBAL < string ScriptClass = "object"; string Script = "Technique=Lighting;"; > = 0.8;

float4 PS() : COLOR0 { return 1; }

technique Phong { pass P0 { PixelShader = compile ps_2_0 PS(); } }
