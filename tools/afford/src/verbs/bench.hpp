// `afford bench`: the parent of the benchmark verbs. Each benchmark is its own file and registers
// itself as a verb named "bench <child>" (e.g. bench_inference.cpp): its add function calls
// bench_command(root) to get the shared parent (created on first use, whatever the registration
// order) and adds its subcommand there. bench.cpp registers "bench" itself so that
// `afford bench --help` lists the children.
#pragma once

#include <CLI/CLI.hpp>

namespace afford::cli {

CLI::App* bench_command(CLI::App& root);

}  // namespace afford::cli
