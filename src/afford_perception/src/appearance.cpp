#include "afford_perception/appearance.hpp"

#include <cmath>

namespace afford::perception {

ColourHistogram colour_histogram(const raw::RgbdFrame& f, const std::vector<int>& indices) {
  ColourHistogram h;
  constexpr int n = ColourHistogram::kBinsPerChannel, shift = 8 - 2;  // 256 / 4 = 64 = 1 << 6
  const int size = f.width * f.height;
  for (int i : indices) {
    if (i < 0 || i >= size) continue;
    const std::uint8_t* c = &f.rgb[3 * static_cast<std::size_t>(i)];
    ++h.bins[((c[0] >> shift) * n + (c[1] >> shift)) * n + (c[2] >> shift)];
    ++h.count;
  }
  return h;
}

double similarity(const ColourHistogram& a, const ColourHistogram& b) {
  if (a.count == 0 || b.count == 0) return 0;
  const double k = static_cast<double>(a.bins.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.bins.size(); ++i) { ma += a.bins[i] / double(a.count); mb += b.bins[i] / double(b.count); }
  ma /= k; mb /= k;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.bins.size(); ++i) {
    const double x = a.bins[i] / double(a.count) - ma, y = b.bins[i] / double(b.count) - mb;
    sab += x * y; saa += x * x; sbb += y * y;
  }
  if (saa <= 0 || sbb <= 0) return 0;
  return sab / std::sqrt(saa * sbb);
}

}  // namespace afford::perception
