// How fast read_mat loads the released files, against a baseline measured in the same run:
// libmatio alone reading every variable of the file (what a plain matio reader would do, before
// any decoding into the Dataset). Prints per file the median wall and CPU time of both and the
// ratio. CPU time is printed because the shared build machine's wall times swing with its load.
//
//   bench_read_mat [--repeat N] [FILE_OR_FOLDER ...]   (default: every folder of
//   $AFFORD_CAD120_DIR/features, else ../shared/cad120/features)
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <matio.h>

#include "afford_dataset/error.hpp"
#include "afford_dataset/mat_file.hpp"

namespace fs = std::filesystem;

namespace {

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

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: bench_read_mat [--repeat N] [FILE_OR_FOLDER ...]\n";
      return 0;
    } else inputs.emplace_back(a);
  }
  if (inputs.empty()) {
    const char* env = std::getenv("AFFORD_CAD120_DIR");
    const fs::path features = fs::path(env && *env ? env : "../shared/cad120") / "features";
    if (!fs::is_directory(features)) {
      std::cerr << "no features folder at " << features << " (set AFFORD_CAD120_DIR or name files)\n";
      return 2;
    }
    for (const auto& e : fs::directory_iterator(features))
      if (fs::exists(e.path() / "CAD120.mat")) inputs.push_back(e.path());
    std::sort(inputs.begin(), inputs.end());
  }
  std::cout << "read_mat vs libmatio reading every variable (baseline), median of " << repeat << " runs\n"
            << std::left << std::setw(16) << "file" << std::right << std::setw(10) << "segments"
            << std::setw(14) << "read_mat ms" << std::setw(10) << "(cpu)" << std::setw(14)
            << "baseline ms" << std::setw(10) << "(cpu)" << std::setw(12) << "ratio cpu" << "\n";
  std::vector<double> ratios;
  for (const auto& in : inputs) {
    const fs::path file = fs::is_directory(in) ? in / "CAD120.mat" : in;
    try {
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
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
  }
  std::sort(ratios.begin(), ratios.end());
  if (!ratios.empty())
    std::cout << "ratio baseline/read_mat (cpu, median over files): " << std::setprecision(1)
              << ratios[ratios.size() / 2] << "x\n";
  return 0;
}
