/* The C interface of the installed package's generated gains (plant.h): the
 * same sample sequence as main.cpp, the same lines. */
#include <stdio.h>

#include "plant.h"

int main(void) {
    float samples[PLANT_SENSOR_COUNT];
    unsigned k;
    unsigned j;
    static plant_instance controller;
    plant_init(&controller);
    for (k = 0; k < 20; ++k) {
        for (j = 0; j < PLANT_SENSOR_COUNT; ++j) samples[j] = 0.01f * (float)((j + k) % 7);
        printf("%a\n", (double)plant_step(&controller, samples));
    }
    printf("flags %u taps %u\n", (unsigned)plant_status(&controller).flags, (unsigned)PLANT_TAP_COUNT);
    return 0;
}
