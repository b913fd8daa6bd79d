// Sensor faults on what the controller sees: the injector alone, then the loop
// with the firmware controller (paper case (i) at T = 0.01, the coarse stand-in
// of the figures in docs/results.md, closed loop).
#include "loop_support.hpp"
#include "pide/sim/run.hpp"
#include "pide/sim/sample_faults.hpp"
#include "pide/status.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SampleFault fault(SampleFaultKind kind, std::vector<std::size_t> sensors, double t_s, std::size_t steps,
                  double value = kNaN) {
    SampleFault f;
    f.kind = kind;
    f.sensors = std::move(sensors);
    f.t_s = t_s;
    f.steps = steps;
    f.value = value;
    return f;
}

RunResult faulty_run(std::vector<SampleFault> faults, double t_end_s = 30.0,
                     const std::string& config = "case_i_t010.conf") {
    RunSettings settings;
    settings.t_end_s = t_end_s;
    settings.field_times = 2;
    settings.faults = std::move(faults);
    return run(test_config(config), Scenario::compensated, settings);
}

const TraceRow& row_at(const RunResult& result, double t_s) {
    for (const TraceRow& row : result.trace)
        if (std::fabs(row.t_s - t_s) < 1e-9) return row;
    throw std::out_of_range("no trace row at t = " + std::to_string(t_s));
}

}  // namespace

TEST_CASE("sim: faults start at the first sample instant at or after t and last their samples") {
    CHECK(first_fault_sample(0.0, 0.01) == 0);
    CHECK(first_fault_sample(5.0, 0.01) == 500);
    CHECK(first_fault_sample(0.07, 0.01) == 7);  // 7.000000000000001 periods: the tolerance
    CHECK(first_fault_sample(5.001, 0.01) == 501);
    CHECK(samples_within(5.0, 0.2, 0.01) == 20);     // 5.00, 5.01, ..., 5.19
    CHECK(samples_within(5.001, 0.005, 0.01) == 0);  // no instant in [5.001, 5.006)
    FaultInjector injector({fault(SampleFaultKind::nan, {0, 2}, 0.02, 2), fault(SampleFaultKind::stuck, {1}, 0.01, 3),
                            fault(SampleFaultKind::spike, {3}, 0.03, 1, 1e3),
                            fault(SampleFaultKind::stuck, {2}, 0.03, SampleFault::kUntilTheEnd, -7.0)},
                           0.01, 4);
    std::vector<std::vector<double>> seen;
    for (std::size_t k = 0; k < 6; ++k) {
        const double first = 10.0 * static_cast<double>(k);
        std::vector<double> samples{first, first + 1, first + 2, first + 3};
        injector.apply(k, samples);
        seen.push_back(samples);
    }
    CHECK(seen[0] == std::vector<double>{0, 1, 2, 3});
    CHECK(seen[1] == std::vector<double>{10, 11, 12, 13});  // sensor 1 stuck from here at its reading, 11
    CHECK(std::isnan(seen[2][0]));
    CHECK(seen[2][1] == 11.0);
    CHECK(std::isnan(seen[2][2]));
    CHECK(seen[3][1] == 11.0);
    CHECK(std::isnan(seen[3][0]));
    CHECK(seen[3][2] == -7.0);  // the later stuck fault overrides the burst
    CHECK(seen[3][3] == 1e3);   // the spike: one sample
    CHECK(seen[4] == std::vector<double>{40, 41, -7, 43});
    CHECK(seen[5] == std::vector<double>{50, 51, -7, 53});
}

TEST_CASE("sim: a fault the loop cannot apply is refused, naming it") {
    const auto refused = [](SampleFault f) {
        try {
            FaultInjector({fault(SampleFaultKind::nan, {0}, 0.0, 1), f}, 0.01, 11);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    CHECK(refused(fault(SampleFaultKind::nan, {11}, 0.0, 1)).find("fault 2: sensor 11") != std::string::npos);
    CHECK(refused(fault(SampleFaultKind::nan, {}, 0.0, 1)).find("fault 2: no sensors") != std::string::npos);
    CHECK(refused(fault(SampleFaultKind::nan, {1}, 0.0, 0)).find("lasts no sample") != std::string::npos);
    CHECK(refused(fault(SampleFaultKind::nan, {1}, -1.0, 1)).find("t must be >= 0") != std::string::npos);
    CHECK(refused(fault(SampleFaultKind::spike, {1}, 0.0, 1)).find("finite value") != std::string::npos);
}

TEST_CASE("sim: case (i) converges after a 50-step NaN burst on 10 sensors, and the trace flags those steps") {
    const RunResult clean = faulty_run({});
    const RunResult burst = faulty_run({fault(SampleFaultKind::nan, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 5.0, 50)});
    CHECK(norm_at(burst, 30.0) <= 1e-6);
    CHECK(norm_at(burst, 30.0) <= 2.0 * norm_at(clean, 30.0) + 1e-12);
    std::size_t flagged = 0;
    for (const TraceRow& row : burst.trace) {
        const bool in_burst = row.t_s > 5.0 - 1e-9 && row.t_s < 5.5 - 1e-9;
        CAPTURE(row.t_s);
        CHECK(row.status == (in_burst ? pide::kSensorSampleBad : pide::kStatusOk));
        CHECK(row.bad_samples == (in_burst ? 10u : 0u));
        flagged += row.status != 0 ? 1 : 0;
    }
    CHECK(flagged == 50);
    for (const TraceRow& row : clean.trace) CHECK(row.status == pide::kStatusOk);
}

TEST_CASE("sim: an outlet dropout puts the controller in its safe state, and the loop recovers") {
    // 0.2 time units = 20 samples: bad outlet from t = 6, safe_output (0) from the 5th on.
    const RunResult clean = faulty_run({}, 7.0);
    const RunResult result = faulty_run({fault(SampleFaultKind::nan, {100}, 6.0, samples_within(6.0, 0.2, 0.01))});
    CHECK(row_at(result, 6.0).status == pide::kOutletSampleBad);
    CHECK(row_at(result, 6.03).status == pide::kOutletSampleBad);
    CHECK(row_at(result, 6.04).status == (pide::kOutletSampleBad | pide::kSafeOutput));
    CHECK(row_at(result, 6.04).input == 0.0);
    CHECK(row_at(result, 6.19).status == (pide::kOutletSampleBad | pide::kSafeOutput));
    CHECK(row_at(result, 6.2).status == pide::kStatusOk);
    CHECK(row_at(result, 6.0).outlet == row_at(clean, 6.0).outlet);  // the trace holds the plant's outlet
    CHECK(std::isfinite(row_at(result, 6.1).outlet));
    CHECK(norm_at(result, 30.0) <= 1e-4);
}

TEST_CASE("sim: a spike on the outlet is what the controller sees, not the plant, and the loop recovers") {
    const RunResult clean = faulty_run({});
    const RunResult spiked = faulty_run({fault(SampleFaultKind::spike, {100}, 8.0, 1, 1e3)});
    CHECK(row_at(spiked, 8.0).outlet == doctest::Approx(row_at(clean, 8.0).outlet));
    CHECK(row_at(spiked, 8.0).status == pide::kStatusOk);  // finite: accepted
    // The spike, in the controller's outlet history, drives U over the next D2; the plant feels it from t = 8 + D1.
    CHECK(std::fabs(row_at(spiked, 8.5).input - row_at(clean, 8.5).input) > 1.0);
    CHECK(norm_at(spiked, 9.0) == doctest::Approx(norm_at(clean, 9.0)).epsilon(1e-6));
    CHECK(max_norm_from(spiked, 9.0) > 1.0);
    CHECK(norm_at(spiked, 30.0) <= 1e-5);
}

TEST_CASE("sim: a sensor stuck from t = 4 keeps the loop away from zero, and nothing flags it") {
    const RunResult stuck = faulty_run({fault(SampleFaultKind::stuck, {30}, 4.0, SampleFault::kUntilTheEnd)}, 20.0);
    for (const TraceRow& row : stuck.trace) CHECK(row.status == pide::kStatusOk);
    const RunResult clean = faulty_run({}, 20.0);
    CHECK(norm_at(stuck, 20.0) > 100.0 * norm_at(clean, 20.0));
}

TEST_CASE("sim: a 1e30 spike outside sensor_range is a flagged fault, and the loop converges as without it") {
    const std::string config = "case_i_t010_sensor_range.conf";  // sensor_range = -10, 10
    const RunResult clean = faulty_run({}, 30.0, config);
    const RunResult spiked = faulty_run(
        {fault(SampleFaultKind::spike, {0}, 8.0, 1, 1e30), fault(SampleFaultKind::spike, {100}, 9.0, 1, -20.0)}, 30.0,
        config);
    CHECK(row_at(spiked, 8.0).status == pide::kSensorSampleBad);
    CHECK(row_at(spiked, 9.0).status == pide::kOutletSampleBad);
    std::size_t flagged = 0;
    double largest_input_change = 0.0;
    for (std::size_t i = 0; i < spiked.trace.size(); ++i) {
        flagged += spiked.trace[i].status != pide::kStatusOk ? 1 : 0;
        largest_input_change = std::fmax(largest_input_change, std::fabs(spiked.trace[i].input - clean.trace[i].input));
    }
    CHECK(flagged == 2);
    // The held samples are one period old: the input changes by far less than the loop's own size.
    CHECK(largest_input_change <= 1e-3);
    CHECK(norm_at(spiked, 30.0) <= 1e-6);
}
