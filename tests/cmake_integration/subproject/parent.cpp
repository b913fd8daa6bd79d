// The parent's program on the subproject's generated C interface.
#include "parent.h"

int main() {
    static float samples[PARENT_SENSOR_COUNT] = {};
    parent_init();
    return parent_step(samples) == 0.0f ? 0 : 1;
}
