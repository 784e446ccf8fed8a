// The one error type of the dataset library: every reader and writer throws it for bad input, and
// its message always names the file, the video (when one is concerned) and the problem, e.g.
//   /data/CAD120.mat: video 0126141638: X has 90359 values, expected 12 x 7530
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace afford::dataset {

class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string video, std::string problem)
      : std::runtime_error(compose(file, video, problem)),
        file_(std::move(file)), video_(std::move(video)), problem_(std::move(problem)) {}

  const std::string& file() const { return file_; }        // the input file or folder
  const std::string& video() const { return video_; }      // empty when no video is concerned
  const std::string& problem() const { return problem_; }  // what is wrong, in words

 private:
  static std::string compose(const std::string& f, const std::string& v, const std::string& p) {
    std::string m = f.empty() ? std::string("<no file>") : f;
    if (!v.empty()) m += ": video " + v;
    return m + ": " + p;
  }
  std::string file_, video_, problem_;
};

}  // namespace afford::dataset
