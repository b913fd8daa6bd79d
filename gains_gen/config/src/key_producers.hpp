// The producers of the key table (pide/gains/config_keys.hpp), one per key:
// each reads its key into Config and checks it, also against the keys above
// it in the table. check_plant runs after all of them.
#pragma once

#include "key_reader.hpp"

namespace pide::gains {

// plant_keys.cpp: the plant, c and f as expressions or tables, and its delays.
void produce_c(const KeyReader& key, Config& config);
void produce_c_table(const KeyReader& key, Config& config);
void produce_f(const KeyReader& key, Config& config);
void produce_f_table(const KeyReader& key, Config& config);
void produce_d1(const KeyReader& key, Config& config);
void produce_d2(const KeyReader& key, Config& config);
/// c and f finite on dense samples, and c(0) = c(1) = 0 unless allow_discontinuous_kernels.
void check_plant(const ConfigEntries& file, const Config& config);

// law_keys.cpp: the controller's sampling, feedback and law.
void produce_period(const KeyReader& key, Config& config);
void produce_feedback(const KeyReader& key, Config& config);
void produce_filter_tolerance(const KeyReader& key, Config& config);
void produce_sensors(const KeyReader& key, Config& config);
void produce_quadrature(const KeyReader& key, Config& config);
void produce_scalar(const KeyReader& key, Config& config);
void produce_reconstruction(const KeyReader& key, Config& config);
void produce_source_correction(const KeyReader& key, Config& config);
void produce_hold_midpoint(const KeyReader& key, Config& config);
void produce_namespace(const KeyReader& key, Config& config);
void produce_history_sums(const KeyReader& key, Config& config);
void produce_history_tolerance(const KeyReader& key, Config& config);

// limit_keys.cpp: the settings the controller stores at the header's scalar.
void produce_output_filter_tau(const KeyReader& key, Config& config);
void produce_saturation(const KeyReader& key, Config& config);
void produce_sensor_range(const KeyReader& key, Config& config);
void produce_command_limit(const KeyReader& key, Config& config);

// solver_keys.cpp: the solver's grid, the table budget, the kernels' continuity.
void produce_grid(const KeyReader& key, Config& config);
void produce_max_grid(const KeyReader& key, Config& config);
void produce_tolerance(const KeyReader& key, Config& config);
void produce_allow_discontinuous_kernels(const KeyReader& key, Config& config);
void produce_max_table_bytes(const KeyReader& key, Config& config);

}  // namespace pide::gains
