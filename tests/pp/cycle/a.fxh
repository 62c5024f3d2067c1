float in_a;
#include "b.fxh"
