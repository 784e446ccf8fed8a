// The one OpenCV translation unit of perception: HoG and colour histograms of image crops.
#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "features.hpp"

namespace afford::perception::detail {

std::vector<float> appearance_features(const raw::RgbdFrame& f, const ImageBox& box) {
  int x1 = static_cast<int>(std::floor(std::clamp(box.x1, 0.0, f.width - 1.0)));
  int y1 = static_cast<int>(std::floor(std::clamp(box.y1, 0.0, f.height - 1.0)));
  int x2 = static_cast<int>(std::ceil(std::clamp(box.x2, 0.0, f.width - 1.0)));
  int y2 = static_cast<int>(std::ceil(std::clamp(box.y2, 0.0, f.height - 1.0)));
  auto widen = [](int& a, int& b, int limit) {
    while (b - a + 1 < 8) {
      if (a > 0) --a;
      if (b - a + 1 < 8 && b < limit - 1) ++b;
    }
  };
  widen(x1, x2, f.width);
  widen(y1, y2, f.height);
  const cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  const cv::Mat crop = rgb(cv::Rect(x1, y1, x2 - x1 + 1, y2 - y1 + 1));
  cv::Mat small, grey;
  cv::resize(crop, small, cv::Size(kHogWindow, kHogWindow), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, grey, cv::COLOR_RGB2GRAY);
  static const cv::HOGDescriptor hog(cv::Size(kHogWindow, kHogWindow), cv::Size(16, 16), cv::Size(8, 8),
                                     cv::Size(8, 8), 9);
  std::vector<float> out;
  hog.compute(grey, out);
  out.resize(kHogDims, 0.f);
  std::vector<float> hist(kColourDims, 0.f);
  for (int y = 0; y < small.rows; ++y)
    for (int x = 0; x < small.cols; ++x) {
      const cv::Vec3b c = small.at<cv::Vec3b>(y, x);
      ++hist[(c[0] >> 6) * 16 + (c[1] >> 6) * 4 + (c[2] >> 6)];
    }
  for (float& h : hist) h /= float(small.rows * small.cols);
  out.insert(out.end(), hist.begin(), hist.end());
  return out;
}

}  // namespace afford::perception::detail
