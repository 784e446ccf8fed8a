// `afford bench mat`: how fast afford_dataset's read_mat loads the released CAD120.mat files,
// against a baseline measured in the same run: libmatio alone reading every variable of the file
// (what a plain matio reader does before any decoding into the Dataset). Per file the median wall
// and CPU time of both and the ratio; CPU time because a shared machine's wall times swing with
// its load.
#include <matio.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "afford_dataset/mat_file.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_mat_verb {

namespace fs = std::filesystem;
using afford::cli::ExitError;

struct Timing {
  double wall_ms, cpu_ms;
};

Timing median_of(int repeat, const std::function<void()>& f) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeat; ++i) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

void matio_read_all(const fs::path& file) {
  mat_t* m = Mat_Open(file.string().c_str(), MAT_ACC_RDONLY);
  if (!m) throw std::runtime_error("libmatio cannot open " + file.string());
  while (matvar_t* v = Mat_VarReadNext(m)) Mat_VarFree(v);
  Mat_Close(m);
}

// Every <features>/<segmentation>/CAD120.mat, by name.
std::vector<fs::path> released_files(const fs::path& features) {
  if (!fs::is_directory(features))
    throw ExitError{2, "no features folder at " + features.string() + " (name files or folders)"};
  std::vector<fs::path> inputs;
  for (const auto& e : fs::directory_iterator(features))
    if (fs::exists(e.path() / "CAD120.mat")) inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

void run(int repeat, std::vector<fs::path> inputs) {
  std::cout << "read_mat vs libmatio reading every variable (baseline), median of " << repeat << " runs\n"
            << std::left << std::setw(16) << "file" << std::right << std::setw(10) << "segments"
            << std::setw(14) << "read_mat ms" << std::setw(10) << "(cpu)" << std::setw(14)
            << "baseline ms" << std::setw(10) << "(cpu)" << std::setw(12) << "ratio cpu" << "\n";
  std::vector<double> ratios;
  for (const auto& in : inputs) {
    const fs::path file = fs::is_directory(in) ? in / "CAD120.mat" : in;
    std::size_t segments = 0;
    const Timing ours = median_of(repeat, [&] {
      const auto ds = afford::dataset::read_mat(file);
      segments = 0;
      for (const auto& v : ds.videos) segments += v.segments.size();
    });
    const Timing base = median_of(repeat, [&] { matio_read_all(file); });
    const double ratio = base.cpu_ms / std::max(ours.cpu_ms, 1e-3);
    ratios.push_back(ratio);
    std::cout << std::left << std::setw(16) << (fs::is_directory(in) ? in.filename() : in.stem()).string()
              << std::right << std::setw(10) << segments << std::fixed << std::setprecision(0)
              << std::setw(14) << ours.wall_ms << std::setw(10) << ours.cpu_ms << std::setw(14)
              << base.wall_ms << std::setw(10) << base.cpu_ms << std::setprecision(1)
              << std::setw(11) << ratio << "x\n";
  }
  std::sort(ratios.begin(), ratios.end());
  if (!ratios.empty())
    std::cout << "ratio baseline/read_mat (cpu, median over files): " << std::setprecision(1)
              << ratios[ratios.size() / 2] << "x\n";
}

void add_bench_mat(CLI::App& root) {
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "mat", "Read speed of the released CAD120.mat files (afford_dataset's read_mat) against "
             "libmatio alone reading every variable, measured in the same run");
  static int repeat = 5;
  static std::vector<std::string> inputs;
  static std::string features = "../shared/cad120/features";
  cmd->add_option("inputs", inputs, "CAD120.mat files or the folders holding them (default: every one under --features)");
  cmd->add_option("--features", features, "Folder of segmentation folders");
  cmd->add_option("--repeat", repeat, "Runs of each (the median is printed)")->check(CLI::PositiveNumber);
  cmd->callback([] {
    std::vector<fs::path> files(inputs.begin(), inputs.end());
    if (files.empty()) files = released_files(features);
    try {
      run(repeat, std::move(files));
    } catch (const std::exception& e) {
      throw ExitError{1, std::string("bench mat: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench mat", add_bench_mat);

}  // namespace bench_mat_verb
