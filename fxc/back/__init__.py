"""Code generators: `glsl` (GLSL 330 core / 450 core text plus reflection)."""
