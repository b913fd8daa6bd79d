// pide/gains/output_steps.hpp - every change the output stage makes to the file system
// is one step, counted, and a test hook stops the process at a chosen step.
//
// Steps: a scratch file written and synced, a rename, a removal (of a file, a scratch
// folder or a journal), a folder created for a rename. The kill tests set
//
//     PIDE_TEST_KILL_AFTER_STEP=N     the process signals itself right after its N-th step
//     PIDE_TEST_KILL_SIGNAL=KILL|INT|TERM   the signal (default KILL)
//
// and walk N = 1, 2, ... until a run finishes; nothing else sets them. With INT or TERM
// the step waits until the cleanup thread has the signal (interrupt_cleanup.hpp), so the
// process stops at the end of the section that step is in.
#pragma once

namespace pide::gains {

/// Counts one step (thread-safe) and applies the test hook.
void output_step();

}  // namespace pide::gains
