// The rules of the `namespace` key: every name accepted gives a header that
// compiles as C++17 and GNU C++17 after <cerrno>, <cstdint>, <climits> and
// <cstddef> (tests/gains_gen/check_namespaces.cmake compiles them). Refused,
// in any component: what is not an identifier, keywords and alternative
// tokens, reserved identifiers, names without a lower-case letter (the form
// of NULL, SIZE_MAX, EDOM, ...), errno and offsetof, names GNU modes
// predefine (linux, unix, ...) and std; as the outer name also pide, names
// beginning with an underscore, names ending in _t, objects glibc's <errno.h> declares and GCC's built-in C
// library functions (memcmp, sin, ...).
#pragma once

#include <string>
#include <string_view>

namespace pide::gains {

/// Why `value` cannot be the namespace of a header; empty when it can.
std::string namespace_problem(std::string_view value);

}  // namespace pide::gains
