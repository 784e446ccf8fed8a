// `afford bench runtime`: afford_runtime vs plain Fast DDS between two processes (bench.hpp).
#include <iostream>

#include <afford_runtime/bench.hpp>

#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_runtime_verb {

using afford::cli::ExitError;

void add_bench_runtime(CLI::App& root) {
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "runtime",
      "Latency (median, p99) and throughput of a 100-byte message and a 640x480 RGB-D image "
      "between two processes, through afford_runtime and through plain Fast DDS, with the "
      "overhead ratios (goal: < 1.10); with --secure, also through DDS Security");
  static afford::runtime::bench::Options o;
  cmd->add_option("--small", o.small_round_trips, "Round trips of the 100-byte message")->check(CLI::PositiveNumber);
  cmd->add_option("--images", o.image_round_trips, "Round trips of the image")->check(CLI::PositiveNumber);
  cmd->add_option("--window", o.window, "Messages in flight in the throughput runs")->check(CLI::Range(1, 15));
  cmd->add_option("--rounds", o.rounds, "The layers take turns this many times (samples pooled)")->check(CLI::PositiveNumber);
  cmd->add_option("--domain", o.domain_id, "DDS domain (default: $ROS_DOMAIN_ID)");
  cmd->add_option("--secure", o.secure_keystore,
                  "Also measure afford_runtime between participants with DDS Security (a keystore of "
                  "tools/security/create_keystore.sh, for this domain), and print the cost of "
                  "encryption against the unsecured runtime")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--secure-enclave", o.secure_enclave, "The keystore's enclave both secured participants use")
      ->capture_default_str();
  cmd->callback([] {
    try {
      afford::runtime::bench::run(o, std::cout);
    } catch (const std::exception& e) {
      throw ExitError{1, std::string("bench runtime: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench runtime", add_bench_runtime);

}  // namespace bench_runtime_verb
