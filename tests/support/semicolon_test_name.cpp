// A doctest test case whose name holds ';', built but never registered: the check of
// cmake/PideCheckTestNames.cmake must refuse it (test "test registration: ...").
#include <doctest/doctest.h>

TEST_CASE("a name cut by ctest; the second half matches nothing") { CHECK(1 + 1 == 2); }
