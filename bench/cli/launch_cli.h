#pragma once
// The `bench run` options that choose how a sweep's cells run: --cell, --launcher, --jobs and the
// SLURM settings.

#include "bench/launch/launch_options.h"

#include <CLI/CLI.hpp>

namespace mb::bench {

/// Adds --launcher, --jobs, --partition, --time, --cpus-per-task, --mem, --max-parallel and
/// --sbatch-arg to `command`, filling `options`.
void addLaunchOptions(CLI::App& command, LaunchOptions& options);

}  // namespace mb::bench
