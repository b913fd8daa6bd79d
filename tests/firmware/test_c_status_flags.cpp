// The C interface's status macros (plant.h, which gains_gen writes from
// pide::kStatusFlags) against the C++ flags of pide/status.hpp, each pair
// named here by hand; and the flags as distinct single bits.
#include <doctest/doctest.h>

#include <cstdint>
#include <iterator>
#include <string_view>

#include "pide/status.hpp"
#include "plant.h"

TEST_CASE("C interface: each status macro equals the C++ flag of its name") {
    struct Pair {
        const char* name;
        std::uint32_t macro;
        std::uint32_t flag;
    };
    const Pair pairs[] = {
        {"SENSOR_SAMPLE_BAD", PLANT_STATUS_SENSOR_SAMPLE_BAD, pide::kSensorSampleBad},
        {"OUTLET_SAMPLE_BAD", PLANT_STATUS_OUTLET_SAMPLE_BAD, pide::kOutletSampleBad},
        {"SAFE_OUTPUT", PLANT_STATUS_SAFE_OUTPUT, pide::kSafeOutput},
        {"SATURATED", PLANT_STATUS_SATURATED, pide::kSaturated},
        {"COMMAND_NOT_FINITE", PLANT_STATUS_COMMAND_NOT_FINITE, pide::kCommandNotFinite},
        {"COMMAND_OUT_OF_RANGE", PLANT_STATUS_COMMAND_OUT_OF_RANGE, pide::kCommandOutOfRange},
    };
    CHECK(PLANT_STATUS_OK == pide::kStatusOk);
    CHECK(pide::kStatusOk == 0);
    REQUIRE(std::size(pairs) == pide::kStatusFlagCount);
    std::uint32_t seen = 0;
    for (std::size_t i = 0; i < std::size(pairs); ++i) {
        const Pair& p = pairs[i];
        CAPTURE(p.name);
        CHECK(p.macro == p.flag);
        CHECK(p.flag != 0);
        CHECK((p.flag & (p.flag - 1)) == 0);  // a single bit
        CHECK((seen & p.flag) == 0);          // not another flag's
        seen |= p.flag;
        CHECK(std::string_view(pide::kStatusFlags[i].c_name) == p.name);
        CHECK(pide::kStatusFlags[i].flag == p.flag);
    }
}
