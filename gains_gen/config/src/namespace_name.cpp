#include "namespace_name.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

#include "text.hpp"

namespace pide::gains {

namespace {

// The C++20 keywords ([lex.key]), the alternative tokens ([lex.digraph]) and
// typeof, a keyword of GCC and Clang in GNU modes.
constexpr std::string_view kCppKeywords[] = {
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

// Macros of the standard headers that are not in upper case (those in upper
// case, NULL, SIZE_MAX, EDOM, ..., are refused by their form).
constexpr std::string_view kLowerCaseLibraryMacros[] = {"errno", "offsetof"};

// Predefined by GCC and Clang in GNU modes (-std=gnu++17), besides their
// reserved spellings __linux__ etc., on some targets.
constexpr std::string_view kGnuPredefinedMacros[] = {"linux", "unix", "i386",    "sun",  "sparc",  "mips",
                                                     "vax",   "m68k", "mc68000", "hppa", "powerpc"};

// Declared at global scope by glibc's <errno.h> (GCC's C++ defines _GNU_SOURCE).
constexpr std::string_view kGlobalObjects[] = {"program_invocation_name", "program_invocation_short_name"};

// C library functions that GCC declares built in at global scope (GCC 12,
// glibc; C++17 and GNU C++17): a namespace of such a name gets
// -Wbuiltin-declaration-mismatch, and after <cmath> or <cstring> it does not compile.
constexpr std::string_view kBuiltinFunctions[] = {"abort",
                                                  "abs",
                                                  "acos",
                                                  "acosf",
                                                  "acosh",
                                                  "acoshf",
                                                  "acoshl",
                                                  "acosl",
                                                  "aligned_alloc",
                                                  "alloca",
                                                  "asin",
                                                  "asinf",
                                                  "asinh",
                                                  "asinhf",
                                                  "asinhl",
                                                  "asinl",
                                                  "atan",
                                                  "atan2",
                                                  "atan2f",
                                                  "atan2l",
                                                  "atanf",
                                                  "atanh",
                                                  "atanhf",
                                                  "atanhl",
                                                  "atanl",
                                                  "bcmp",
                                                  "bcopy",
                                                  "bzero",
                                                  "calloc",
                                                  "cbrt",
                                                  "cbrtf",
                                                  "cbrtl",
                                                  "ceil",
                                                  "ceilf",
                                                  "ceill",
                                                  "copysign",
                                                  "copysignf",
                                                  "copysignl",
                                                  "cos",
                                                  "cosf",
                                                  "cosh",
                                                  "coshf",
                                                  "coshl",
                                                  "cosl",
                                                  "drem",
                                                  "dremf",
                                                  "dreml",
                                                  "erf",
                                                  "erfc",
                                                  "erfcf",
                                                  "erfcl",
                                                  "erff",
                                                  "erfl",
                                                  "execl",
                                                  "execle",
                                                  "execlp",
                                                  "execv",
                                                  "execve",
                                                  "execvp",
                                                  "exit",
                                                  "exp",
                                                  "exp10",
                                                  "exp10f",
                                                  "exp10l",
                                                  "exp2",
                                                  "exp2f",
                                                  "exp2l",
                                                  "expf",
                                                  "expl",
                                                  "expm1",
                                                  "expm1f",
                                                  "expm1l",
                                                  "fabs",
                                                  "fabsf",
                                                  "fabsl",
                                                  "fdim",
                                                  "fdimf",
                                                  "fdiml",
                                                  "feclearexcept",
                                                  "fegetenv",
                                                  "fegetexceptflag",
                                                  "fegetround",
                                                  "feholdexcept",
                                                  "feraiseexcept",
                                                  "fesetenv",
                                                  "fesetexceptflag",
                                                  "fesetround",
                                                  "fetestexcept",
                                                  "feupdateenv",
                                                  "ffs",
                                                  "ffsl",
                                                  "ffsll",
                                                  "finite",
                                                  "finitef",
                                                  "finitel",
                                                  "floor",
                                                  "floorf",
                                                  "floorl",
                                                  "fma",
                                                  "fmaf",
                                                  "fmal",
                                                  "fmax",
                                                  "fmaxf",
                                                  "fmaxl",
                                                  "fmin",
                                                  "fminf",
                                                  "fminl",
                                                  "fmod",
                                                  "fmodf",
                                                  "fmodl",
                                                  "fork",
                                                  "fprintf",
                                                  "fputc",
                                                  "fputc_unlocked",
                                                  "fputs",
                                                  "fputs_unlocked",
                                                  "free",
                                                  "frexp",
                                                  "frexpf",
                                                  "frexpl",
                                                  "fscanf",
                                                  "fwrite",
                                                  "fwrite_unlocked",
                                                  "gamma",
                                                  "gammaf",
                                                  "gammal",
                                                  "hypot",
                                                  "hypotf",
                                                  "hypotl",
                                                  "ilogb",
                                                  "ilogbf",
                                                  "ilogbl",
                                                  "imaxabs",
                                                  "index",
                                                  "isalnum",
                                                  "isalpha",
                                                  "isascii",
                                                  "isblank",
                                                  "iscntrl",
                                                  "isdigit",
                                                  "isgraph",
                                                  "isinf",
                                                  "isinff",
                                                  "isinfl",
                                                  "islower",
                                                  "isnan",
                                                  "isnanf",
                                                  "isnanl",
                                                  "isprint",
                                                  "ispunct",
                                                  "isspace",
                                                  "isupper",
                                                  "iswalnum",
                                                  "iswalpha",
                                                  "iswblank",
                                                  "iswcntrl",
                                                  "iswdigit",
                                                  "iswgraph",
                                                  "iswlower",
                                                  "iswprint",
                                                  "iswpunct",
                                                  "iswspace",
                                                  "iswupper",
                                                  "iswxdigit",
                                                  "isxdigit",
                                                  "j0",
                                                  "j0f",
                                                  "j0l",
                                                  "j1",
                                                  "j1f",
                                                  "j1l",
                                                  "jn",
                                                  "jnf",
                                                  "jnl",
                                                  "labs",
                                                  "ldexp",
                                                  "ldexpf",
                                                  "ldexpl",
                                                  "lgamma",
                                                  "lgamma_r",
                                                  "lgammaf",
                                                  "lgammaf_r",
                                                  "lgammal",
                                                  "lgammal_r",
                                                  "llabs",
                                                  "llrint",
                                                  "llrintf",
                                                  "llrintl",
                                                  "llround",
                                                  "llroundf",
                                                  "llroundl",
                                                  "log",
                                                  "log10",
                                                  "log10f",
                                                  "log10l",
                                                  "log1p",
                                                  "log1pf",
                                                  "log1pl",
                                                  "log2",
                                                  "log2f",
                                                  "log2l",
                                                  "logb",
                                                  "logbf",
                                                  "logbl",
                                                  "logf",
                                                  "logl",
                                                  "lrint",
                                                  "lrintf",
                                                  "lrintl",
                                                  "lround",
                                                  "lroundf",
                                                  "lroundl",
                                                  "malloc",
                                                  "memchr",
                                                  "memcmp",
                                                  "memcpy",
                                                  "memmove",
                                                  "mempcpy",
                                                  "memset",
                                                  "modf",
                                                  "modff",
                                                  "modfl",
                                                  "nan",
                                                  "nanf",
                                                  "nanl",
                                                  "nearbyint",
                                                  "nearbyintf",
                                                  "nearbyintl",
                                                  "nextafter",
                                                  "nextafterf",
                                                  "nextafterl",
                                                  "nexttoward",
                                                  "nexttowardf",
                                                  "nexttowardl",
                                                  "posix_memalign",
                                                  "pow",
                                                  "powf",
                                                  "powl",
                                                  "printf",
                                                  "putc",
                                                  "putc_unlocked",
                                                  "putchar",
                                                  "putchar_unlocked",
                                                  "puts",
                                                  "realloc",
                                                  "remainder",
                                                  "remainderf",
                                                  "remainderl",
                                                  "remquo",
                                                  "remquof",
                                                  "remquol",
                                                  "rindex",
                                                  "rint",
                                                  "rintf",
                                                  "rintl",
                                                  "round",
                                                  "roundeven",
                                                  "roundevenf",
                                                  "roundevenl",
                                                  "roundf",
                                                  "roundl",
                                                  "scalb",
                                                  "scalbf",
                                                  "scalbl",
                                                  "scalbln",
                                                  "scalblnf",
                                                  "scalblnl",
                                                  "scalbn",
                                                  "scalbnf",
                                                  "scalbnl",
                                                  "scanf",
                                                  "signbit",
                                                  "significand",
                                                  "significandf",
                                                  "significandl",
                                                  "sin",
                                                  "sincos",
                                                  "sincosf",
                                                  "sincosl",
                                                  "sinf",
                                                  "sinh",
                                                  "sinhf",
                                                  "sinhl",
                                                  "sinl",
                                                  "snprintf",
                                                  "sprintf",
                                                  "sqrt",
                                                  "sqrtf",
                                                  "sqrtl",
                                                  "sscanf",
                                                  "stpcpy",
                                                  "stpncpy",
                                                  "strcasecmp",
                                                  "strcat",
                                                  "strchr",
                                                  "strcmp",
                                                  "strcpy",
                                                  "strcspn",
                                                  "strdup",
                                                  "strftime",
                                                  "strlen",
                                                  "strncasecmp",
                                                  "strncat",
                                                  "strncmp",
                                                  "strncpy",
                                                  "strndup",
                                                  "strnlen",
                                                  "strpbrk",
                                                  "strrchr",
                                                  "strspn",
                                                  "strstr",
                                                  "tan",
                                                  "tanf",
                                                  "tanh",
                                                  "tanhf",
                                                  "tanhl",
                                                  "tanl",
                                                  "tgamma",
                                                  "tgammaf",
                                                  "tgammal",
                                                  "toascii",
                                                  "tolower",
                                                  "toupper",
                                                  "towlower",
                                                  "towupper",
                                                  "trunc",
                                                  "truncf",
                                                  "truncl",
                                                  "vfprintf",
                                                  "vfscanf",
                                                  "vprintf",
                                                  "vscanf",
                                                  "vsnprintf",
                                                  "vsprintf",
                                                  "vsscanf",
                                                  "y0",
                                                  "y0f",
                                                  "y0l",
                                                  "y1",
                                                  "y1f",
                                                  "y1l",
                                                  "yn",
                                                  "ynf",
                                                  "ynl"};

template <std::size_t N>
bool listed(const std::string_view (&names)[N], std::string_view name) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

bool ends_with(std::string_view text, std::string_view end) {
    return text.size() >= end.size() && text.substr(text.size() - end.size()) == end;
}

/// Why one component of a namespace cannot be used (outer: the first, at global scope).
std::string component_problem(std::string_view part, bool outer) {
    const bool identifier =
        !part.empty() && (std::isalpha(static_cast<unsigned char>(part.front())) || part.front() == '_') &&
        std::all_of(part.begin(), part.end(),
                    [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; });
    if (!identifier) return "not a C++ namespace name (identifiers separated by '::')";
    const std::string name = text::quoted(part);
    if (listed(kCppKeywords, part)) return name + " is a C++ keyword; choose another name";
    if (part.find("__") != std::string_view::npos ||
        (part.size() > 1 && part[0] == '_' && std::isupper(static_cast<unsigned char>(part[1]))))
        return name + " is a reserved identifier";
    if (std::none_of(part.begin(), part.end(), [](char ch) { return std::islower(static_cast<unsigned char>(ch)); }))
        return name +
               " has no lower-case letter, the form of macro names (such as NULL, SIZE_MAX, EDOM of <cstddef>, "
               "<cstdint>, <cerrno>); choose a name with a lower-case letter";
    if (listed(kLowerCaseLibraryMacros, part))
        return name + " is a macro of the C++ standard library (<cerrno>, <cstddef>); choose another name";
    if (listed(kGnuPredefinedMacros, part))
        return name +
               " is predefined as a macro by GCC and Clang in GNU modes (-std=gnu++17) on some targets; "
               "choose another name";
    // std in any component: the header writes std::array and std::uint32_t
    // unqualified by '::' (the paper headers' bytes), which inside x::std name x::std.
    // A nested pide is harmless: the header names the library as ::pide.
    if (part == "std")
        return "namespace 'std' belongs to the library (in any component: inside it the header's std:: names would "
               "not resolve); choose another";
    if (!outer) return {};
    if (part == "pide") return "namespace 'pide' belongs to the library; choose another";
    if (part.front() == '_')
        return name +
               " begins with an underscore, reserved at global scope ([lex.name]; GCC declares _exit built "
               "in there); choose another outer name";
    if (ends_with(part, "_t"))
        return name +
               " ends in _t, the names of types at global scope (size_t, uint32_t, ... of <cstddef> and "
               "<cstdint>; POSIX reserves the suffix); choose another outer name";
    if (listed(kGlobalObjects, part))
        return name + " is declared at global scope by <cerrno> (glibc); choose another outer name";
    if (listed(kBuiltinFunctions, part))
        return name +
               " is a C library function that GCC declares built in at global scope "
               "(-Wbuiltin-declaration-mismatch; an error after <cmath> or <cstring>); choose another outer name";
    return {};
}

}  // namespace

std::string namespace_problem(std::string_view value) {
    bool outer = true;
    for (;;) {
        const std::size_t separator = value.find("::");
        if (std::string problem = component_problem(value.substr(0, separator), outer); !problem.empty())
            return problem;
        if (separator == std::string_view::npos) return {};
        value.remove_prefix(separator + 2);
        outer = false;
    }
}

}  // namespace pide::gains
