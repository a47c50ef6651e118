// toml++'s implementation, compiled in the fuzz build (TOML_HEADER_ONLY=0 everywhere), so that
// the TOML parser carries the fuzzer's coverage instrumentation and the sanitizers.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
