#include "case/mixedcase.FXH"
float after;
