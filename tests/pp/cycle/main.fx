float main_start;
#include "a.fxh"
float main_end;
