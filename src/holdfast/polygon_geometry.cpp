#include "holdfast/polygon_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace holdfast::polygon_geometry {
namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
  return std::sqrt(ex * ex + ey * ey);  // coordinates stay within 1e100 (workable_size)
}

namespace {

// Whether segments ab and cd cross (each separates the other's ends) or come within `tolerance`.
Contact2 segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d, double tolerance) {
  // Apart by more than the tolerance along an axis: the cheap answer for most pairs tried.
  if (std::min(a.x, b.x) > std::max(c.x, d.x) + tolerance || std::min(c.x, d.x) > std::max(a.x, b.x) + tolerance ||
      std::min(a.y, b.y) > std::max(c.y, d.y) + tolerance || std::min(c.y, d.y) > std::max(a.y, b.y) + tolerance) {
    return Contact2::none;
  }
  const double o1 = cross(a, b, c), o2 = cross(a, b, d), o3 = cross(c, d, a), o4 = cross(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return Contact2::cross;
  }
  const double gap = std::min({distance_to_segment(c, a, b), distance_to_segment(d, a, b),
                               distance_to_segment(a, c, d), distance_to_segment(b, c, d)});
  return gap <= tolerance ? Contact2::touch : Contact2::none;
}

struct Box2 {
  double x0, y0, x1, y1;
};

// Finds the pair of non-adjacent segments (i < j, the lowest i, then the lowest j) that cross
// or touch, if any. Segments are registered in the cells of a grid that their pieces (each at
// most one cell long, with a margin of twice the tolerance) overlap; only segments sharing a cell
// are compared. The registrations are sorted, so the whole costs O(n log n) when cells hold few
// segments, as on refined or tessellated outlines. A cell holding many (a cluster of tiny
// segments among long ones) is searched the same way with a finer grid, down to 12 levels.
class SelfIntersection {
 public:
  SelfIntersection(const std::vector<Eigen::Vector3d>& vertices, double tolerance) : tolerance_(tolerance) {
    points_.reserve(vertices.size());
    for (const auto& v : vertices) points_.push_back({v.x(), v.y()});
  }

  // Returns {i, j, kind}; kind none when the polygon is simple.
  std::tuple<int, int, Contact2> find() {
    const int n = static_cast<int>(points_.size());
    if (n < 4) return {-1, -1, Contact2::none};  // every pair of a triangle's sides is adjacent
    Box2 box{points_[0].x, points_[0].y, points_[0].x, points_[0].y};
    double perimeter = 0.0;
    for (int i = 0; i < n; ++i) {
      const Point2& p = points_[i];
      box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
      const double dx = points_[(i + 1) % n].x - p.x, dy = points_[(i + 1) % n].y - p.y;
      perimeter += std::sqrt(dx * dx + dy * dy);
    }
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    search(all, box, perimeter / n, 0);
    return {best_i_, best_j_, best_kind_};
  }

 private:
  static constexpr std::size_t kDirect = 32;  // segments compared pairwise without a finer grid
  static constexpr int kMaxDepth = 12;

  bool adjacent(int i, int j) const {
    const int n = static_cast<int>(points_.size());
    return j == i || (i + 1) % n == j || (j + 1) % n == i;
  }

  void compare(int i, int j) {
    if (i > j) std::swap(i, j);
    if (adjacent(i, j) || (best_i_ >= 0 && std::make_pair(i, j) >= std::make_pair(best_i_, best_j_))) return;
    const int n = static_cast<int>(points_.size());
    const Contact2 kind =
        segments_meet(points_[i], points_[(i + 1) % n], points_[j], points_[(j + 1) % n], tolerance_);
    if (kind != Contact2::none) {
      best_i_ = i;
      best_j_ = j;
      best_kind_ = kind;
    }
  }

  void compare_all(const std::vector<int>& ids) {
    for (std::size_t a = 0; a < ids.size(); ++a) {
      for (std::size_t b = a + 1; b < ids.size(); ++b) compare(ids[a], ids[b]);
    }
  }

  // The segments `ids` that may meet inside `box`, on a grid of cells of side about `cell`.
  void search(const std::vector<int>& ids, const Box2& box, double cell, int depth) {
    if (ids.size() <= kDirect || depth >= kMaxDepth) {
      compare_all(ids);
      return;
    }
    const double margin = 2.0 * tolerance_ + 1e-15 * std::max({std::abs(box.x0), std::abs(box.x1), std::abs(box.y0),
                                                              std::abs(box.y1)});
    const double width = box.x1 - box.x0, height = box.y1 - box.y0;
    cell = std::max({cell, 4.0 * margin, std::max(width, height) / 1e6});
    const auto columns = static_cast<std::uint64_t>(width / cell) + 1, rows = static_cast<std::uint64_t>(height / cell) + 1;
    const int n = static_cast<int>(points_.size());
    std::vector<std::pair<std::uint64_t, int>> cells;  // (cell, segment)
    cells.reserve(4 * ids.size());
    for (int id : ids) {
      const Point2 a = points_[id], b = points_[(id + 1) % n];
      // The part of the segment inside the box (with the margin), then pieces a cell long.
      double t0 = 0.0, t1 = 1.0;
      if (!clip(a, b, box, margin, t0, t1)) continue;
      const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)) * (t1 - t0);
      const auto pieces = static_cast<std::uint64_t>(std::min(length / cell, 1e7)) + 1;
      for (std::uint64_t k = 0; k < pieces; ++k) {
        const double s0 = t0 + (t1 - t0) * static_cast<double>(k) / pieces;
        const double s1 = t0 + (t1 - t0) * static_cast<double>(k + 1) / pieces;
        const Point2 p{a.x + s0 * (b.x - a.x), a.y + s0 * (b.y - a.y)}, q{a.x + s1 * (b.x - a.x), a.y + s1 * (b.y - a.y)};
        const auto c0 = cell_index(std::min(p.x, q.x) - margin - box.x0, cell, columns);
        const auto c1 = cell_index(std::max(p.x, q.x) + margin - box.x0, cell, columns);
        const auto r0 = cell_index(std::min(p.y, q.y) - margin - box.y0, cell, rows);
        const auto r1 = cell_index(std::max(p.y, q.y) + margin - box.y0, cell, rows);
        for (auto c = c0; c <= c1; ++c) {
          for (auto r = r0; r <= r1; ++r) cells.emplace_back(c * rows + r, id);
        }
      }
    }
    sort_by_cell(cells);
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    std::vector<int> run;
    for (std::size_t first = 0; first < cells.size();) {
      std::size_t last = first;
      run.clear();
      while (last < cells.size() && cells[last].first == cells[first].first) run.push_back(cells[last++].second);
      if (run.size() <= kDirect) {
        compare_all(run);
      } else {
        const std::uint64_t c = cells[first].first / rows, r = cells[first].first % rows;
        const Box2 sub{box.x0 + c * cell, box.y0 + r * cell, box.x0 + (c + 1) * cell, box.y0 + (r + 1) * cell};
        search(run, sub, cell / std::ceil(std::sqrt(static_cast<double>(run.size()))), depth + 1);
      }
      first = last;
    }
  }

  // A stable radix sort on the cell (a polygon's cells come in long rising and falling runs, on
  // which std::sort's median-of-three pivots degrade); segments were added in ascending order.
  static void sort_by_cell(std::vector<std::pair<std::uint64_t, int>>& cells) {
    if (cells.size() < 4096) {  // the counting passes would cost more than they save
      std::stable_sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      return;
    }
    std::uint64_t largest = 0;
    for (const auto& entry : cells) largest = std::max(largest, entry.first);
    std::vector<std::pair<std::uint64_t, int>> sorted(cells.size());
    for (int shift = 0; shift < 64 && (largest >> shift) != 0; shift += 16) {
      std::vector<std::size_t> start(65537, 0);
      for (const auto& entry : cells) ++start[((entry.first >> shift) & 0xffff) + 1];
      for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
      for (const auto& entry : cells) sorted[start[(entry.first >> shift) & 0xffff]++] = entry;
      cells.swap(sorted);
    }
  }

  static std::uint64_t cell_index(double offset, double cell, std::uint64_t count) {
    if (!(offset > 0.0)) return 0;
    return std::min(static_cast<std::uint64_t>(offset / cell), count - 1);
  }

  // Liang-Barsky: the parameters [t0, t1] of a + t (b - a) inside the box grown by `margin`.
  static bool clip(const Point2& a, const Point2& b, const Box2& box, double margin, double& t0, double& t1) {
    const double d[2] = {b.x - a.x, b.y - a.y};
    const double lo[2] = {box.x0 - margin - a.x, box.y0 - margin - a.y};
    const double hi[2] = {box.x1 + margin - a.x, box.y1 + margin - a.y};
    for (int k = 0; k < 2; ++k) {
      if (d[k] == 0.0) {
        if (lo[k] > 0.0 || hi[k] < 0.0) return false;
        continue;
      }
      double enter = lo[k] / d[k], leave = hi[k] / d[k];
      if (enter > leave) std::swap(enter, leave);
      t0 = std::max(t0, enter);
      t1 = std::min(t1, leave);
      if (t0 > t1) return false;
    }
    return true;
  }

  std::vector<Point2> points_;
  double tolerance_;
  int best_i_ = -1, best_j_ = -1;
  Contact2 best_kind_ = Contact2::none;
};

}  // namespace

std::tuple<int, int, Contact2> self_intersection(const std::vector<Eigen::Vector3d>& vertices, double tolerance) {
  return SelfIntersection(vertices, tolerance).find();
}

}  // namespace holdfast::polygon_geometry
