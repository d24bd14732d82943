#pragma once
/// @file Ctrl-C (SIGINT) and SIGTERM during `proprotor optimize` and `proprotor hv`: the first
/// signal asks the running solves to stop after their current iteration (optim::SolverOptions::
/// stop_requested), so their outputs are written as for a time limit (status "interrupted") and a
/// sweep starts no new point; a second signal ends the process at once (the default action).
#include <atomic>

namespace proprotor::scenarios {

/// The process-wide stop request, read by SolveManeuver's solves and the H-V sweep.
std::atomic<bool>& InterruptFlag();

/// Installs the handler for SIGINT and SIGTERM (idempotent). It sets InterruptFlag(), says so on
/// stderr and restores the default action for the next signal.
void InstallInterruptHandler();

}  // namespace proprotor::scenarios
