// The confusion-matrix picture, drawn with OpenCV (kept apart so only this file sees OpenCV).
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "afford_evaluation/results.hpp"
#include "afford_files/atomic_write.hpp"

namespace afford::evaluation {

void write_confusion_png(const std::filesystem::path& file, const ConfusionMatrix& m,
                         const std::vector<std::string>& names, const std::string& title) {
  const int k = m.classes();
  if (static_cast<int>(names.size()) != k)
    throw std::invalid_argument("write_confusion_png: class names do not match the matrix");
  const int cell = 46, left = 150, top = 170, pad = 20;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::Mat img(top + k * cell + pad + 30, left + k * cell + pad, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 24}, font, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "rows: predicted, columns: true (fraction of each true class)",
              {10, img.rows - 12}, font, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
  for (int t = 0; t < k; ++t) {
    const double col_total = static_cast<double>(m.tc(t));
    for (int p = 0; p < k; ++p) {
      const double f = col_total > 0 ? m.at(p, t) / col_total : 0.0;
      const cv::Rect r(left + t * cell, top + p * cell, cell, cell);
      // White (0) to dark blue (1).
      const cv::Scalar colour(255 - 100 * f, 255 - 215 * f, 255 - 235 * f);
      cv::rectangle(img, r, colour, cv::FILLED);
      cv::rectangle(img, r, {200, 200, 200}, 1);
      if (m.at(p, t) > 0) {
        char txt[8];
        std::snprintf(txt, sizeof txt, "%.2f", f);
        cv::putText(img, txt, {r.x + 5, r.y + cell / 2 + 5}, font, 0.4,
                    f > 0.5 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      }
    }
  }
  for (int i = 0; i < k; ++i) {
    cv::putText(img, names[i], {8, top + i * cell + cell / 2 + 5}, font, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
    // Column names written horizontally into a strip, then turned upright.
    cv::Mat strip(cell, top - 40, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(strip, names[i], {4, cell / 2 + 5}, font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::Mat upright;
    cv::rotate(strip, upright, cv::ROTATE_90_COUNTERCLOCKWISE);
    upright.copyTo(img(cv::Rect(left + i * cell, 36, upright.cols, upright.rows)));
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error(file.string() + ": cannot encode PNG");
  files::write_file_atomically(file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace afford::evaluation
