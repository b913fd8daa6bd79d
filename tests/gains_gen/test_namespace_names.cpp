// The `namespace` key: every name gains_gen accepts must give a header that
// compiles (C++17 and GNU C++17, after <cerrno>, <cstdint>, <climits> and
// <cstddef>), so keywords, the macros of those headers and of the compiler,
// and the types they declare at global scope are refused with a reason.
// check_namespaces.cmake compiles the accepted names with the host compiler.
#include "pide/gains/config.hpp"

#include <doctest/doctest.h>

#include <string>

namespace {

using pide::gains::ConfigError;
using pide::gains::parse_config;

const std::string kPlant = "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n";

std::string error_of(const std::string& name) {
    try {
        (void)parse_config(kPlant + "namespace = " + name + "\n", "plant.conf");
    } catch (const ConfigError& error) {
        return error.what();
    }
    return {};
}

bool starts_with(const std::string& text, const std::string& start) { return text.rfind(start, 0) == 0; }
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// C++20's keywords ([lex.key]) and alternative tokens ([lex.digraph]), and GNU's typeof.
const char* const kKeywords[] = {
    "alignas",       "alignof",     "asm",       "auto",      "bool",         "break",
    "case",          "catch",       "char",      "char8_t",   "char16_t",     "char32_t",
    "class",         "concept",     "const",     "consteval", "constexpr",    "constinit",
    "const_cast",    "continue",    "co_await",  "co_return", "co_yield",     "decltype",
    "default",       "delete",      "do",        "double",    "dynamic_cast", "else",
    "enum",          "explicit",    "export",    "extern",    "false",        "float",
    "for",           "friend",      "goto",      "if",        "inline",       "int",
    "long",          "mutable",     "namespace", "new",       "noexcept",     "nullptr",
    "operator",      "private",     "protected", "public",    "register",     "reinterpret_cast",
    "requires",      "return",      "short",     "signed",    "sizeof",       "static",
    "static_assert", "static_cast", "struct",    "switch",    "template",     "this",
    "thread_local",  "throw",       "true",      "try",       "typedef",      "typeid",
    "typename",      "union",       "unsigned",  "using",     "virtual",      "void",
    "volatile",      "wchar_t",     "while",     "and",       "and_eq",       "bitand",
    "bitor",         "compl",       "not",       "not_eq",    "or",           "or_eq",
    "xor",           "xor_eq",      "typeof"};

}  // namespace

TEST_CASE("namespace: every C++ keyword and alternative token is refused, in any component") {
    for (const char* keyword : kKeywords) {
        CAPTURE(keyword);
        const std::string name = keyword;
        CHECK(error_of(name) == "plant.conf:7: key 'namespace': value '" + name + "': '" + name +
                                    "' is a C++ keyword; choose another name");
        CHECK(contains(error_of("board::" + name), "'" + name + "' is a C++ keyword"));
    }
}

TEST_CASE("namespace: macros of <cstdint>, <climits>, <cstddef> and <cerrno> are refused") {
    for (const char* macro : {"NULL", "UINT32_MAX", "SIZE_MAX", "INT64_MAX", "CHAR_BIT", "INT8_C", "PTRDIFF_MIN",
                              "EDOM", "ERANGE", "EINVAL", "WCHAR_MAX", "X", "A1", "ABC_2"}) {
        CAPTURE(macro);
        const std::string message = error_of(macro);
        CHECK(starts_with(message, "plant.conf:7: key 'namespace': value '" + std::string(macro) + "': '" + macro +
                                       "' has no lower-case letter, the form of macro names (such as NULL, SIZE_MAX, "
                                       "EDOM of <cstddef>, <cstdint>, <cerrno>)"));
        CHECK(contains(error_of("a::" + std::string(macro)), "has no lower-case letter"));
    }
    for (const char* macro : {"errno", "offsetof"}) {
        CAPTURE(macro);
        CHECK(error_of(macro) ==
              "plant.conf:7: key 'namespace': value '" + std::string(macro) + "': '" + macro +
                  "' is a macro of the C++ standard library (<cerrno>, <cstddef>); choose another name");
        CHECK(contains(error_of("a::" + std::string(macro)), "is a macro of the C++ standard library"));
    }
}

TEST_CASE("namespace: names that compilers predefine as macros in GNU modes are refused") {
    for (const char* macro : {"linux", "unix", "i386", "sun", "sparc", "mips", "vax", "m68k", "powerpc"}) {
        CAPTURE(macro);
        CHECK(error_of(macro) == "plant.conf:7: key 'namespace': value '" + std::string(macro) + "': '" + macro +
                                     "' is predefined as a macro by GCC and Clang in GNU modes (-std=gnu++17) on "
                                     "some targets; choose another name");
        CHECK(contains(error_of("board::" + std::string(macro)), "is predefined as a macro"));
    }
}

TEST_CASE("namespace: the types and objects the C headers declare at global scope are refused as the outer name") {
    for (const char* type : {"size_t", "ptrdiff_t", "max_align_t", "nullptr_t", "uint32_t", "int_least8_t", "intptr_t",
                             "uintmax_t", "error_t", "my_t"}) {
        CAPTURE(type);
        CHECK(error_of(type) == "plant.conf:7: key 'namespace': value '" + std::string(type) + "': '" + type +
                                    "' ends in _t, the names of types at global scope (size_t, uint32_t, ... of "
                                    "<cstddef> and <cstdint>; POSIX reserves the suffix); choose another outer name");
        CHECK(error_of("board::" + std::string(type)).empty());  // inside another namespace it is harmless
    }
    for (const char* object : {"program_invocation_name", "program_invocation_short_name"}) {
        CAPTURE(object);
        CHECK(contains(error_of(object), "is declared at global scope by <cerrno> (glibc)"));
        CHECK(error_of("board::" + std::string(object)).empty());
    }
}

TEST_CASE("namespace: an outer name beginning with an underscore is reserved at global scope") {
    CHECK(error_of("_gains") ==
          "plant.conf:7: key 'namespace': value '_gains': '_gains' begins with an underscore, "
          "reserved at global scope ([lex.name]; GCC declares _exit built in there); choose "
          "another outer name");
    CHECK(contains(error_of("_exit"), "begins with an underscore"));
    CHECK(error_of("board::_gains").empty());
}

TEST_CASE("namespace: C library functions that GCC declares built in are refused as the outer name") {
    for (const char* function : {"memcmp", "sin", "exp", "abs", "strlen", "printf", "malloc", "j1", "index", "isnan"}) {
        CAPTURE(function);
        CHECK(error_of(function) == "plant.conf:7: key 'namespace': value '" + std::string(function) + "': '" +
                                        function +
                                        "' is a C library function that GCC declares built in at global scope "
                                        "(-Wbuiltin-declaration-mismatch; an error after <cmath> or <cstring>); choose "
                                        "another outer name");
        CHECK(error_of("board::" + std::string(function)).empty());
    }
}

TEST_CASE("namespace: odd but valid names are still accepted") {
    for (const char* name : {"a",
                             "x1",
                             "Gains",
                             "Null",
                             "null",
                             "nul_",
                             "errno_",
                             "linux_gains",
                             "unix2",
                             "while_",
                             "xor1",
                             "wchar",
                             "size",
                             "t",
                             "gains_t2",
                             "board::size_t",
                             "board::error_t",
                             "x::program_invocation_name",
                             "board::j1",
                             "board::memcmp",
                             "Scalar",
                             "plant::Gains",
                             "a::b::c::d",
                             "board::pide",
                             "std_",
                             "stdx::pide_",
                             "module",
                             "import",
                             "final",
                             "override",
                             "Uint32_max",
                             "int8",
                             "i386_",
                             "x::_y",
                             "sun_"}) {
        CAPTURE(name);
        CHECK(error_of(name).empty());
    }
}

TEST_CASE("namespace: the existing rules still hold") {
    CHECK(contains(error_of("9lives"), "not a C++ namespace name"));
    CHECK(contains(error_of("a::"), "not a C++ namespace name"));
    CHECK(contains(error_of("_Gains"), "'_Gains' is a reserved identifier"));
    CHECK(contains(error_of("a__b"), "'a__b' is a reserved identifier"));
    CHECK(contains(error_of("std"), "namespace 'std' belongs to the library"));
    CHECK(contains(error_of("pide"), "namespace 'pide' belongs to the library"));
}
