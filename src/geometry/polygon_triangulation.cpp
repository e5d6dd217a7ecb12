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

// The reflex corners in a static 2D tree (median splits, alternating axes, stored in place),
// so that an ear test looks only at the corners in the ear's bounding box: in O(log r) for
// the small boxes of local ears, whatever the distribution. (A uniform grid of sqrt(r) x
// sqrt(r) cells is not enough: on a circle of 200,000 corners whose float coordinates make
// every other corner slightly reflex, the occupied cells hold ~sqrt(r) corners each.)
// Corners clipped or turned convex stay in the tree; the caller's test skips them.
class ReflexTree {
 public:
  ReflexTree(const std::vector<Point>& p, const std::vector<uint32_t>& reflex) : p_(p) {
    for (uint32_t r : reflex)
      if (std::isfinite(p[r].x) && std::isfinite(p[r].y)) order_.push_back(r);
    build(0, order_.size(), 0);
  }

  // Calls f(corner) for the corners inside the box [a, b] until one returns true.
  template <class F>
  bool anyIn(Point a, Point b, F&& f) const {
    return query(0, order_.size(), 0, a, b, f);
  }

 private:
  static constexpr size_t kLeaf = 8;

  void build(size_t lo, size_t hi, int axis) {
    if (hi - lo <= kLeaf) return;
    size_t mid = lo + (hi - lo) / 2;
    std::nth_element(order_.begin() + lo, order_.begin() + mid, order_.begin() + hi,
                     [&](uint32_t x, uint32_t y) { return p_[x][axis] < p_[y][axis]; });
    build(lo, mid, 1 - axis);
    build(mid + 1, hi, 1 - axis);
  }

  bool inBox(const Point& q, const Point& a, const Point& b) const {
    return q.x >= a.x && q.x <= b.x && q.y >= a.y && q.y <= b.y;
  }

  template <class F>
  bool query(size_t lo, size_t hi, int axis, const Point& a, const Point& b, F& f) const {
    if (hi - lo <= kLeaf) {
      for (size_t i = lo; i < hi; ++i)
        if (inBox(p_[order_[i]], a, b) && f(order_[i])) return true;
      return false;
    }
    // Left of mid: coordinates <= the split; right: >= it.
    size_t mid = lo + (hi - lo) / 2;
    const Point& q = p_[order_[mid]];
    if (inBox(q, a, b) && f(order_[mid])) return true;
    if (a[axis] <= q[axis] && query(lo, mid, 1 - axis, a, b, f)) return true;
    return b[axis] >= q[axis] && query(mid + 1, hi, 1 - axis, a, b, f);
  }

  const std::vector<Point>& p_;
  std::vector<uint32_t> order_;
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
  // neighbours are clipped, so the tree only ever holds too many (checked by the flags).
  std::vector<uint32_t> reflexList;
  for (uint32_t i = 0; i < n; ++i)
    if ((reflex[i] = isReflex(i))) reflexList.push_back(i);
  ReflexTree tree(p, reflexList);

  auto isEar = [&](uint32_t i) {
    ++counted.earTests;
    uint32_t a = prev[i], c = next[i];
    const Point &pa = p[a], &pb = p[i], &pc = p[c];
    // A corner exactly in line with its neighbours (a straight 180 degrees, or a spike back
    // along its edge) is clipped as a zero-area triangle: nothing can lie inside it. Kept, such
    // corners would never be ears, and a polygon whose clipped remainder is a straight run of
    // them (a comb's valleys) would stall every turn, at n ear tests per triangle.
    if (cross(pa, pb, pc) == 0.0) return true;
    if (reflex[i]) return false;
    Point boxLo = glm::min(pa, glm::min(pb, pc)), boxHi = glm::max(pa, glm::max(pb, pc));
    bool blocked = tree.anyIn(boxLo, boxHi, [&](uint32_t r) {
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
