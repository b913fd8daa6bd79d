// pide/gains/gains.hpp - everything of the gains generator library in one include.
#pragma once

#include "pide/gains/atomic_file.hpp"
#include "pide/gains/c_api_writer.hpp"
#include "pide/gains/commit_journal.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/csv_writer.hpp"
#include "pide/gains/digest.hpp"
#include "pide/gains/expression.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/header_writer.hpp"
#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/report_writer.hpp"
#include "pide/gains/scratch_files.hpp"
#include "pide/gains/spline.hpp"
#include "pide/gains/table_budget.hpp"
#include "pide/gains/table_file.hpp"
