// `afford bench`: only the parent subcommand; the benchmarks attach themselves (bench.hpp).
#include "verbs/bench.hpp"

#include "verb_registry.hpp"

namespace afford::cli {

CLI::App* bench_command(CLI::App& root) {
  for (auto* sub : root.get_subcommands([](CLI::App* a) { return a->get_name() == "bench"; }))
    return sub;
  auto* bench = root.add_subcommand(
      "bench", "Benchmarks that print timings and speed ratios measured in one run");
  bench->require_subcommand(1);
  return bench;
}

namespace bench_verb {
AFFORD_REGISTER_VERB("bench", [](CLI::App& root) { bench_command(root); });
}  // namespace bench_verb

}  // namespace afford::cli
