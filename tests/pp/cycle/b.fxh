float in_b;
#include "a.fxh"
