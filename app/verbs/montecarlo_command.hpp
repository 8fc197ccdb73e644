#pragma once
// etalon montecarlo CAMPAIGN [--runs N] [--seed S] [--threads T] [--json FILE] [--csv FILE]
//                            [--replay K [--law ID]] [--dry-run]
// etalon montecarlo --plan P C
// A campaign file's runs (docs/campaign.md) over threads, and over MPI ranks when started by
// mpirun or srun: the per-law summary on stdout and in --json, one row per run and law in --csv.
// --replay K flies run K alone (one law: --law when the campaign has several) and writes its
// samples (docs/scenario.md columns) to --csv; --dry-run draws the runs without flying them, writes
// the drawn inputs to --csv and checks that each drawn value reached the built run. --plan prints the
// runs without failure needed to state "converged in >= P of cases at confidence C".
// Exit status: 0 every run converged (dry run: every draw reached its run), 1 some did not or were
// refused (the summary names them), 2 bad input (before any run), 70 internal error.
#include <CLI/CLI.hpp>

namespace etalon::app {

// Adds `montecarlo`; its callback runs and throws CLI::RuntimeError(status) (as `simulate`).
CLI::App* add_montecarlo_command(CLI::App& app);

}  // namespace etalon::app
