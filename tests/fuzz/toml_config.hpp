#pragma once
// Included before every source of the fuzz build (-include): toml++ as the program gets it.
// Debian's libtomlplusplus.so, which the main build links, is built by GCC with NDEBUG: its
// assertions are off and TOML_ASSERT_ASSUME is nothing. Here toml++'s sources are compiled by
// clang without NDEBUG, which would turn them on (and NDEBUG under clang would make
// TOML_ASSERT_ASSUME a __builtin_assume). toml++ 3.3.0's parse_key asserts a condition its
// callers do not guarantee: a table header "[" followed by a line break fails it, where the
// release library reports a syntax error (tests/fuzz/corpus/case/syntax_bracket_newline.toml).
#define TOML_ASSERT(expr) static_assert(true)
