// Built as C++17 with pide_firmware_options: the generated headers must compile
// where the firmware compiles (-Wconversion -Wshadow -Wdouble-promotion -Werror).
#include <cstddef>

#include "nested_pide_gains.hpp"
#include "small_double_gains.hpp"
#include "small_float_gains.hpp"

std::size_t strict_table_total();

std::size_t strict_table_total() {
    using F = test_gains_float::Gains;
    using D = test_gains::with_double::Gains;
    static_assert(__cplusplus == 201703L, "this translation unit checks the headers as C++17");
    float sum_f = 0.0f;
    for (const float value : F::j1) sum_f += value;
    double sum_d = 0.0;
    for (const double value : D::j0) sum_d += value;
    const bool used = sum_f != 0.0f || sum_d != 0.0;
    return (used ? 0U : 0U) + F::j1.size() + F::g1.size() + F::j0.size() + D::j1.size() + D::g1.size() + D::j0.size();
}

// Inside test_gains::pide::nested a plain pide:: would name test_gains::pide;
// the header's ::pide:: and std:: names still resolve.
static_assert(test_gains::pide::nested::Gains::format_version == ::pide::kGainsFormatVersion,
              "a header in a namespace with a nested pide component compiles");
static_assert(test_gains::pide::nested::Gains::quadrature == ::pide::Quadrature::simpson_alt,
              "its library enumerators resolve");
