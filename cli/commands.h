// The subcommands of `graspkit`, one file each. The CLI is a front end of the application layer (app/): each
// command binds its options to the typed inputs, calls it, and prints the answer.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

namespace graspkit::cli {

void add_inspect_command(CLI::App& app);
void add_repair_command(CLI::App& app);
void add_split_command(CLI::App& app);
void add_decompose_command(CLI::App& app);
void add_quality_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_handover_command(CLI::App& app);
void add_hand_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_export_command(CLI::App& app);

/// Thrown by a command that ran to its end but must exit with this status (a batch with bad meshes: 1).
struct ExitCode {
  int value;
};

}  // namespace graspkit::cli
