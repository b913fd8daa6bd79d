// The parent's program on the subproject's generated C interface.
#include "parent.h"

int main() {
    static float samples[PARENT_SENSOR_COUNT] = {};
    static parent_instance controller;
    parent_init(&controller);
    return parent_step(&controller, samples) == 0.0f ? 0 : 1;
}
