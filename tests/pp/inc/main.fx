// main effect: includes in every supported spelling
#include "common.fxh"
#include <include\\Quad.fxh>
#include <include\Quad.fxh>
#include "guarded.fxh"
#include "guarded.fxh"
#include <sysonly.fxh>
#include "local_first.fxh"
float4 after_includes;
