#include "encoder/encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mb {

ImagesView ImagesView::slice(std::int64_t begin, std::int64_t n) const {
  if (begin < 0 || n < 0 || begin + n > count) throw std::out_of_range("ImagesView::slice out of range");
  return {data + begin * imageBytes(), n, height, width};
}

double minRowCosine(const Features& a, const Features& b) {
  if (a.rows != b.rows || a.dim != b.dim) return -2;
  double worst = 1;
  for (std::int64_t r = 0; r < a.rows; ++r) {
    double ab = 0, aa = 0, bb = 0;
    for (std::int64_t k = 0; k < a.dim; ++k) {
      ab += double(a.row(r)[k]) * b.row(r)[k];
      aa += double(a.row(r)[k]) * a.row(r)[k];
      bb += double(b.row(r)[k]) * b.row(r)[k];
    }
    worst = std::min(worst, ab / std::sqrt(aa * bb + 1e-30));
  }
  return worst;
}

double maxAbsDifference(const Features& a, const Features& b) {
  if (a.rows != b.rows || a.dim != b.dim) return std::numeric_limits<double>::infinity();
  double m = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) m = std::max(m, std::abs(double(a.values[i]) - b.values[i]));
  return m;
}

}  // namespace mb
