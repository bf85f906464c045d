// Felzenszwalb–Huttenlocher exact EDT. Each 1-D pass computes d(q) = min_p (q − p)² + f(p), the lower
// envelope of the parabolas rooted at the samples; every line is padded with an occupied sample at each
// end (index −1 and n) so that the world outside the grid acts as a wall.
#include "quadsteer/world/distance_field.hpp"

#include <algorithm>
#include <cmath>

#include "quadsteer/common/branchless.hpp"

namespace quadsteer {

namespace {

/// Reusable buffers for the 1-D transform d(q) = min_p (q − p)² + f(p) over a line padded with a wall
/// sample at each end: position 0 and n + 1 hold f = 0, the line's own samples are at 1..n.
class LowerEnvelope {
 public:
  explicit LowerEnvelope(int n) : f_(n + 2), d_(n + 2), v_(n + 2), z_num_(n + 3), z_den_(n + 3) {
    f_.front() = f_.back() = 0;
  }

  std::vector<std::int64_t>& f() { return f_; }

  /// The lower envelope of the parabolas (q − p)² + f(p), then its values at every sample. The crossing
  /// points z are kept as exact fractions, so every comparison is exact integer arithmetic.
  const std::vector<std::int64_t>& transform() {
    const int m = static_cast<int>(f_.size());
    int k = 0;  // v_[0..k]: the parabolas of the envelope; z_[j]: where parabola j takes over (z_[0] = −∞)
    v_[0] = 0;
    for (int q = 1; q < m; ++q) {
      std::int64_t num = 0, den = 1;
      for (;;) {
        crossing(v_[k], q, num, den);
        if (k == 0 || num * z_den_[k] > z_num_[k] * den) break;  // beyond z_k: parabola v_k keeps a part
        --k;
      }
      ++k;
      v_[k] = q;
      z_num_[k] = num;
      z_den_[k] = den;
    }
    int j = 0;
    for (int q = 0; q < m; ++q) {
      while (j < k && z_num_[j + 1] < q * z_den_[j + 1]) ++j;
      const std::int64_t dq = q - v_[j];
      d_[q] = dq * dq + f_[v_[j]];
    }
    return d_;
  }

 private:
  /// Where the parabolas rooted at p < q cross: num/den with den > 0.
  void crossing(int p, int q, std::int64_t& num, std::int64_t& den) const {
    num = (f_[q] + std::int64_t{q} * q) - (f_[p] + std::int64_t{p} * p);
    den = 2 * std::int64_t{q - p};
  }

  std::vector<std::int64_t> f_;
  std::vector<std::int64_t> d_;
  std::vector<int> v_;
  std::vector<std::int64_t> z_num_;
  std::vector<std::int64_t> z_den_;
};

}  // namespace

DistanceField::DistanceField(const GridMap& map, const Deadline& deadline)
    : origin_(map.origin()),
      resolution_(map.resolution()),
      width_(map.width()),
      height_(map.height()),
      cols_(map.cols()),
      rows_(map.rows()),
      squared_() {
  assign_within(squared_, static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), std::int32_t{0}, deadline,
                "building the distance field");
  transform_rows(map.cells(), deadline);
  transform_columns(deadline);
}

/// Pass 1, along each row. The 1-D transform of a 0/∞ indicator is the squared distance to the nearest
/// occupied sample, so this pass needs no envelope: one sweep each way (the walls at −1 and cols).
void DistanceField::transform_rows(const std::vector<std::uint8_t>& occupied, const Deadline& deadline) {
  std::vector<std::int32_t> run(static_cast<std::size_t>(cols_));
  for (int r = 0; r < rows_; ++r) {
    deadline.enforce("building the distance field");
    std::int32_t to_left =
        0;  // distance to the nearest occupied cell on the left, the outside at −1 included
    for (int c = 0; c < cols_; ++c) {
      to_left = occupied[index(c, r)] ? 0 : to_left + 1;
      run[c] = to_left;
    }
    std::int32_t to_right = 0;
    for (int c = cols_ - 1; c >= 0; --c) {
      to_right = run[c] == 0 ? 0 : to_right + 1;
      const std::int32_t nearest = std::min(run[c], to_right);
      squared_[index(c, r)] = nearest * nearest;
    }
  }
}

/// Pass 2, along each column over the row results (the padding rows outside are walls). Columns are
/// copied out and back a block at a time so that every memory access reads a whole cache line.
void DistanceField::transform_columns(const Deadline& deadline) {
  constexpr int kBlock = 16;
  LowerEnvelope envelope(rows_);
  std::vector<std::int64_t>& f = envelope.f();
  const std::size_t height = static_cast<std::size_t>(rows_);
  std::vector<std::int32_t> block(kBlock * height);
  for (int c0 = 0; c0 < cols_; c0 += kBlock) {
    deadline.enforce("building the distance field");
    const int n = std::min(kBlock, cols_ - c0);
    for (int r = 0; r < rows_; ++r)
      for (int b = 0; b < n; ++b) block[b * height + r] = squared_[index(c0 + b, r)];
    for (int b = 0; b < n; ++b) {
      for (int r = 0; r < rows_; ++r) f[r + 1] = block[b * height + r];
      const std::vector<std::int64_t>& d = envelope.transform();
      for (int r = 0; r < rows_; ++r) block[b * height + r] = static_cast<std::int32_t>(d[r + 1]);
    }
    for (int r = 0; r < rows_; ++r)
      for (int b = 0; b < n; ++b) squared_[index(c0 + b, r)] = block[b * height + r];
  }
}

double DistanceField::distance_at(int col, int row) const {
  return resolution_ * std::sqrt(static_cast<double>(squared_cells(col, row)));
}

double DistanceField::clearance(double x, double y) const {
  const double to_border = min_of(min_of(x - origin_.x(), origin_.x() + width_ - x),
                                  min_of(y - origin_.y(), origin_.y() + height_ - y));
  if (!(to_border > 0.0)) return 0.0;  // outside, on the border, or NaN
  // Any cell gives a valid bound (triangle inequality), so clamping a border point into the grid is safe.
  const int col = std::min(static_cast<int>((x - origin_.x()) / resolution_), cols_ - 1);
  const int row = std::min(static_cast<int>((y - origin_.y()) / resolution_), rows_ - 1);
  const Vec2 centre{origin_.x() + (col + 0.5) * resolution_, origin_.y() + (row + 0.5) * resolution_};
  const double offset = (Vec2{x, y} - centre).norm();
  const double to_obstacle = distance_at(col, row) - offset - resolution_ * std::sqrt(0.5);
  return max_of(0.0, min_of(to_obstacle, to_border));
}

}  // namespace quadsteer
