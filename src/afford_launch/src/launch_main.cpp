// afford_launch FILE [--domain N] [name:=value ...]: `afford launch` for callers without the CLI
// (test/launch runs the installed one); both are argument parsing in front of
// run_launch_file() (run.hpp), which does the work.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "afford_launch/run.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cout << "usage: afford_launch FILE [--domain N] [name:=value ...]\n"
                 "Starts the containers, components, lifecycle managers and processes of a YAML\n"
                 "launch file, supervises them, and stops them all on Ctrl-C (as `afford launch`).\n";
    return argc < 2 ? 2 : 0;
  }
  int domain = -1;
  std::vector<std::string> words;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--domain") && i + 1 < argc) domain = std::atoi(argv[++i]);
    else words.push_back(argv[i]);
  }
  try {
    return afford::launch::run_launch_file(argv[1], words, domain);
  } catch (const afford::launch::RunError& e) {
    std::cerr << "afford_launch: " << e.what() << "\n";
    return e.exit_code;
  }
}
