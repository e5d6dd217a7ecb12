#include "geometry/polygon_triangulation.h"

#include <algorithm>
#include <cmath>

namespace prisme {
namespace {

using Point = glm::dvec2;

double cross(const Point& a, const Point& b, const Point& c) {  // (b - a) x (c - a)
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The polygon in its plane: the Newell normal (exact for planar polygons, a best fit for
// slightly warped ones) picks the axis to drop, and the other two are ordered so that the
// polygon is counter-clockwise in 2D.
std::vector<Point> project(const std::vector<Vec3>& corners) {
  glm::dvec3 n(0.0);
  for (size_t i = 0, n_ = corners.size(); i < n_; ++i) {
    glm::dvec3 a(corners[i]), b(corners[(i + 1) % n_]);
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  int drop = std::abs(n.x) > std::abs(n.y) ? (std::abs(n.x) > std::abs(n.z) ? 0 : 2)
                                           : (std::abs(n.y) > std::abs(n.z) ? 1 : 2);
  int u = (drop + 1) % 3, v = (drop + 2) % 3;
  if (n[drop] < 0.0) std::swap(u, v);
  std::vector<Point> p(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) p[i] = Point(corners[i][u], corners[i][v]);
  return p;
}

// The reflex corners bucketed in a uniform grid over their bounding box, so that an ear test
// looks only at the corners near the ear (earcut's z-order hash serves the same purpose):
// a long face whose float coordinates make every other corner slightly reflex (200,000
// corners on a circle) would otherwise cost n * r tests.
class ReflexGrid {
 public:
  ReflexGrid(const std::vector<Point>& p, const std::vector<uint32_t>& reflex) {
    if (reflex.empty()) return;
    lo_ = hi_ = p[reflex[0]];
    for (uint32_t r : reflex) lo_ = glm::min(lo_, p[r]), hi_ = glm::max(hi_, p[r]);
    size_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(reflex.size()))));
    Point extent = hi_ - lo_;
    scale_ =
        Point(extent.x > 0.0 ? size_ / extent.x : 0.0, extent.y > 0.0 ? size_ / extent.y : 0.0);
    cells_.resize(static_cast<size_t>(size_) * size_);
    for (uint32_t r : reflex) cells_[cellIndex(cell(p[r].x, 0), cell(p[r].y, 1))].push_back(r);
  }

  // Calls f(corner) for every corner bucketed in a cell that the box [a, b] touches.
  template <class F>
  bool anyIn(Point a, Point b, F&& f) const {
    if (cells_.empty() || a.x > hi_.x || a.y > hi_.y || b.x < lo_.x || b.y < lo_.y) return false;
    int x0 = cell(a.x, 0), x1 = cell(b.x, 0), y0 = cell(a.y, 1), y1 = cell(b.y, 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (uint32_t r : cells_[cellIndex(x, y)])
          if (f(r)) return true;
    return false;
  }

 private:
  int cell(double v, int axis) const {
    // Clamped before the conversion: a box far outside the grid gives a t beyond int,
    // where the conversion is undefined (found by fuzz/obj_fuzzer.cpp).
    const double t = (v - lo_[axis]) * scale_[axis];
    if (!(t > 0.0)) return 0;
    return t >= size_ - 1 ? size_ - 1 : static_cast<int>(t);
  }
  size_t cellIndex(int x, int y) const { return static_cast<size_t>(y) * size_ + x; }

  Point lo_{0.0}, hi_{0.0}, scale_{0.0};
  int size_ = 1;
  std::vector<std::vector<uint32_t>> cells_;
};

}  // namespace

std::vector<std::array<uint32_t, 3>> triangulatePolygon(const std::vector<Vec3>& corners,
                                                        TriangulationWork* work) {
  TriangulationWork counted;
  const uint32_t n = static_cast<uint32_t>(corners.size());
  std::vector<std::array<uint32_t, 3>> triangles;
  if (n < 3) return triangles;
  triangles.reserve(n - 2);
  std::vector<Point> p = project(corners);
  std::vector<uint32_t> prev(n), next(n);
  for (uint32_t i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  std::vector<bool> removed(n, false), reflex(n, false);
  auto isReflex = [&](uint32_t i) { return cross(p[prev[i]], p[i], p[next[i]]) <= 0.0; };
  // Only reflex corners can lie inside an ear; a corner once convex stays convex as
  // neighbours are clipped, so the grid only ever holds too many (checked by the flags).
  std::vector<uint32_t> reflexList;
  for (uint32_t i = 0; i < n; ++i)
    if ((reflex[i] = isReflex(i))) reflexList.push_back(i);
  ReflexGrid grid(p, reflexList);

  auto isEar = [&](uint32_t i) {
    ++counted.earTests;
    if (reflex[i]) return false;
    uint32_t a = prev[i], c = next[i];
    const Point &pa = p[a], &pb = p[i], &pc = p[c];
    Point boxLo = glm::min(pa, glm::min(pb, pc)), boxHi = glm::max(pa, glm::max(pb, pc));
    bool blocked = grid.anyIn(boxLo, boxHi, [&](uint32_t r) {
      ++counted.cornerTests;
      if (removed[r] || !reflex[r] || r == a || r == c) return false;
      const Point& q = p[r];
      if (q == pa || q == pb || q == pc) return false;  // a duplicate corner touches, not inside
      return cross(pa, pb, q) >= 0.0 && cross(pb, pc, q) >= 0.0 && cross(pc, pa, q) >= 0.0;
    });
    return !blocked;
  };

  uint32_t remaining = n, cursor = 0, sinceLastEar = 0;
  while (remaining > 3) {
    // A full turn without an ear: the polygon is self-intersecting or numerically degenerate;
    // clipping the current corner anyway keeps the count of triangles and terminates.
    bool stalled = sinceLastEar > remaining;
    if (!isEar(cursor) && !stalled) {
      cursor = next[cursor];
      ++sinceLastEar;
      continue;
    }
    uint32_t a = prev[cursor], c = next[cursor];
    triangles.push_back({a, cursor, c});
    removed[cursor] = true;
    next[a] = c;
    prev[c] = a;
    --remaining;
    sinceLastEar = 0;
    if (reflex[a]) reflex[a] = isReflex(a);
    if (reflex[c]) reflex[c] = isReflex(c);
    // Skipping a corner before the next test clips every other corner on each turn round the
    // polygon, so triangles stay as local as the corners (ears that keep one corner fixed
    // would fan out over the whole face, and their boxes would cover every reflex corner).
    cursor = next[c];
  }
  uint32_t a = prev[cursor], c = next[cursor];
  triangles.push_back({a, cursor, c});
  if (work) *work = counted;
  return triangles;
}

}  // namespace prisme
