// The `afford bag` subcommands that need DDS (record, play), added by bag.cpp beside the storage ones.
#pragma once

#include <CLI/CLI.hpp>

namespace afford::cli {
void add_bag_record_play(CLI::App& bag);
}
