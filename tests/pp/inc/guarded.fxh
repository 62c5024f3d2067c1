// guarded header
#ifndef GUARDED_FXH
#define GUARDED_FXH
float guarded_value;
#endif // GUARDED_FXH
