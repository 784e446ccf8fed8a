// Stand-alone runner of the runtime benchmark (the same as `afford bench runtime`), for
// measuring before the CLI is rebuilt: afford_runtime_bench_main [small_n image_n [rounds]].
#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "afford_runtime/bench.hpp"

int main(int argc, char** argv) {
  afford::runtime::bench::Options o;
  if (argc > 1) o.small_round_trips = std::atoi(argv[1]);
  if (argc > 2) o.image_round_trips = std::atoi(argv[2]);
  if (argc > 3) o.rounds = std::max(1, std::atoi(argv[3]));
  try {
    afford::runtime::bench::run(o, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "afford_runtime_bench: " << e.what() << "\n";
    return 1;
  }
}
