#ifndef SELF_FX
#define SELF_FX
float once_only;
#include "main.fx"
#endif
