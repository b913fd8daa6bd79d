/* The C interface of the installed package's generated outlet gains
 * (outlet.h): the same outlet sequence as main_outlet.cpp, the same lines. */
#include <stdio.h>

#include "outlet.h"

int main(void) {
    static outlet_instance controller;
    unsigned k;
    outlet_init(&controller);
    for (k = 0; k < 40; ++k) {
        const float y = 0.01f * (float)(k % 7);
        printf("%a\n", (double)outlet_step(&controller, &y));
    }
    printf("flags %u taps %u\n", (unsigned)outlet_status(&controller).flags, (unsigned)OUTLET_TAP_COUNT);
    return 0;
}
