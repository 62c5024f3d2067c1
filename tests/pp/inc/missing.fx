float before;
#include "does_not_exist.fxh"
float after;
#error still processing
