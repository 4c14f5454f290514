#pragma once
// Numbers as short text for cell keys, command lines and tables.

#include <string>

namespace lnslab::native {

/// `x` as short text: integers without a fraction ("60"), others with up to 15 digits ("0.5").
std::string format_number(double x);

}  // namespace lnslab::native
