// The solver's keys: its grid (fixed, or automatic to a tolerance below a cap),
// the budget of the header's tables, and whether discontinuous kernels are accepted.
#include "key_producers.hpp"

namespace pide::gains {

namespace {

constexpr std::string_view kGridLimitReason = ": the solver needs about 16 N^2 bytes, 1.7 GB at the limit";

}  // namespace

void produce_grid(const KeyReader& key, Config& config) {
    if (key.set()) config.grid = key.integer_in(4, kLargestGrid, kGridLimitReason);
}

void produce_max_grid(const KeyReader& key, Config& config) {
    if (key.set()) config.max_grid = key.integer_in(kSmallestMaxGrid, kLargestGrid, kGridLimitReason);
}

void produce_tolerance(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    config.relative_tolerance = key.number();
    if (!(config.relative_tolerance > 0.0 && config.relative_tolerance < 1.0)) key.fail("must be > 0 and < 1");
}

void produce_allow_discontinuous_kernels(const KeyReader& key, Config& config) {
    config.allow_discontinuous_kernels = key.choice<bool, 2>({{{"true", true}, {"false", false}}}, false);
}

void produce_max_table_bytes(const KeyReader& key, Config& config) {
    if (key.set()) config.max_table_bytes = key.integer_in(1, kLargestMaxTableBytes, " (1 TiB)");
}

}  // namespace pide::gains
