#pragma once
// Text form of numbers shared by the writers.

#include <string>

namespace valvefsi::io {

// printf "%.<digits>g"; NaN/inf as "nan", "inf", "-inf".
std::string format_number(double value, int significant_digits);

}  // namespace valvefsi::io
