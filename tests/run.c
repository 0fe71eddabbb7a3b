/* The test runner: every test file in one translation unit with the
   implementation. Prints "N passed, M failed" last; exits 1 on any failure.
   Usage: run_tests [-v] [LABEL]  (run from the repository root). */
#define FLUTTER_IMPLEMENTATION
#include "test.h"

#include "test_theodorsen.c"
#include "test_kmethod.c"
#include "test_poly.c"
#include "test_psolvers.c"
#include "test_flight.c"
#include "test_match.c"
#include "test_modal.c"
#include "test_goland.c"
#include "test_props.c"
#include "test_robust.c"
#include "test_api.c"
#include "test_statespace.c"
#include "test_sensitivity.c"
#include "test_flap.c"
#include "test_pkengine.c"

int main(int argc, char **argv)
{
    const char *label = NULL;
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "-v") == 0) T.verbose = 1;
        else label = argv[i];
    }
    test_theodorsen();
    test_kmethod();
    test_poly();
    test_psolvers();
    test_flight();
    test_match();
    test_modal();
    test_goland();
    test_props();
    test_robust();
    test_api();
    test_statespace();
    test_sensitivity();
    test_flap();
    test_pkengine();
    if (label) printf("%s: ", label);
    printf("%d passed, %d failed\n", T.passed, T.failed);
    return T.failed ? 1 : 0;
}
