// A C++ user translation unit: the declarations only (the implementation is
// compiled separately), the options initialised the way the manual says, and
// the exercise solved. Built with g++ and clang++ -Wall -Wextra -Werror.
#include <cstdio>
#include "flutter.h"

int main()
{
    flutter_section s = { -0.2, -0.1, 20.0, 0.24, 0.4 };
    flutter_options o = FLUTTER_OPTIONS_INIT;
    flutter_point f;
    o.theodorsen = FLUTTER_THEODORSEN_APPROX;
    int st = flutter_k_method(&s, &o, &f);
    if (st != FLUTTER_OK || !(f.speed > 2.170 && f.speed < 2.171)) {
        std::printf("C++ user: FAIL (%s)\n", flutter_strerror(st));
        return 1;
    }
    std::printf("C++ user: ok (V_F = %.6f, approximate C(k))\n", f.speed);
    return 0;
}
