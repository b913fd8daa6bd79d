// No libm in the firmware: every function of <cmath> (C99 and C++11), with its
// float (f) and long double (l) variants, is poisoned. A translation unit
// includes this first and the firmware headers after it, so that any use of
// one of these names in a firmware header, template code included, fails to
// compile ("attempt to use poisoned"). The firmware headers reach no standard
// header that declares them (check_mcu_headers.cmake bans <cmath> and
// <math.h>).
#pragma once

// clang-format off
#pragma GCC poison acos acosf acosl asin asinf asinl atan atanf atanl atan2 atan2f atan2l
#pragma GCC poison cos cosf cosl sin sinf sinl tan tanf tanl
#pragma GCC poison acosh acoshf acoshl asinh asinhf asinhl atanh atanhf atanhl
#pragma GCC poison cosh coshf coshl sinh sinhf sinhl tanh tanhf tanhl
#pragma GCC poison exp expf expl exp2 exp2f exp2l expm1 expm1f expm1l
#pragma GCC poison log logf logl log10 log10f log10l log1p log1pf log1pl log2 log2f log2l logb logbf logbl
#pragma GCC poison frexp frexpf frexpl ldexp ldexpf ldexpl modf modff modfl ilogb ilogbf ilogbl
#pragma GCC poison scalbn scalbnf scalbnl scalbln scalblnf scalblnl
#pragma GCC poison cbrt cbrtf cbrtl fabs fabsf fabsl hypot hypotf hypotl pow powf powl sqrt sqrtf sqrtl
#pragma GCC poison erf erff erfl erfc erfcf erfcl lgamma lgammaf lgammal tgamma tgammaf tgammal
#pragma GCC poison ceil ceilf ceill floor floorf floorl trunc truncf truncl round roundf roundl
#pragma GCC poison lround lroundf lroundl llround llroundf llroundl nearbyint nearbyintf nearbyintl
#pragma GCC poison rint rintf rintl lrint lrintf lrintl llrint llrintf llrintl
#pragma GCC poison fmod fmodf fmodl remainder remainderf remainderl remquo remquof remquol
#pragma GCC poison copysign copysignf copysignl nan nanf nanl nextafter nextafterf nextafterl
#pragma GCC poison nexttoward nexttowardf nexttowardl fdim fdimf fdiml fmax fmaxf fmaxl fmin fminf fminl
#pragma GCC poison fma fmaf fmal
// clang-format on
