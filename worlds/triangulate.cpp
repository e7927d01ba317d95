#include "worlds/triangulate.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace hallway {
namespace {

// A vertex of the circular doubly linked ring being clipped.
struct Node {
  int i = 0;  // index into the polygon's vertices
  double x = 0.0;
  double y = 0.0;
  Node* prev = nullptr;
  Node* next = nullptr;
  bool steiner = false;
};

// Twice the signed area of (p, q, r) with earcut's sign: negative when the
// turn p -> q -> r is counter-clockwise (a convex corner of a CCW ring).
double Area(const Node* p, const Node* q, const Node* r) {
  return (q->y - p->y) * (r->x - q->x) - (q->x - p->x) * (r->y - q->y);
}
bool Equals(const Node* a, const Node* b) { return a->x == b->x && a->y == b->y; }
int Sign(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

bool PointInTriangle(double ax, double ay, double bx, double by, double cx, double cy, double px, double py) {
  return (cx - px) * (ay - py) >= (ax - px) * (cy - py) && (ax - px) * (by - py) >= (bx - px) * (ay - py) &&
         (bx - px) * (cy - py) >= (cx - px) * (by - py);
}

bool OnSegment(const Node* p, const Node* q, const Node* r) {
  return q->x <= std::max(p->x, r->x) && q->x >= std::min(p->x, r->x) && q->y <= std::max(p->y, r->y) &&
         q->y >= std::min(p->y, r->y);
}

bool Intersects(const Node* p1, const Node* q1, const Node* p2, const Node* q2) {
  const int o1 = Sign(Area(p1, q1, p2));
  const int o2 = Sign(Area(p1, q1, q2));
  const int o3 = Sign(Area(p2, q2, p1));
  const int o4 = Sign(Area(p2, q2, q1));
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && OnSegment(p1, p2, q1)) return true;
  if (o2 == 0 && OnSegment(p1, q2, q1)) return true;
  if (o3 == 0 && OnSegment(p2, p1, q2)) return true;
  if (o4 == 0 && OnSegment(p2, q1, q2)) return true;
  return false;
}

bool LocallyInside(const Node* a, const Node* b) {
  return Area(a->prev, a, a->next) < 0 ? Area(a, b, a->next) >= 0 && Area(a, a->prev, b) >= 0
                                       : Area(a, b, a->prev) < 0 || Area(a, a->next, b) < 0;
}

bool MiddleInside(const Node* a, const Node* b) {
  const Node* p = a;
  bool inside = false;
  const double px = (a->x + b->x) / 2, py = (a->y + b->y) / 2;
  do {
    if (((p->y > py) != (p->next->y > py)) && p->next->y != p->y &&
        (px < (p->next->x - p->x) * (py - p->y) / (p->next->y - p->y) + p->x)) {
      inside = !inside;
    }
    p = p->next;
  } while (p != a);
  return inside;
}

bool IntersectsPolygon(const Node* a, const Node* b) {
  const Node* p = a;
  do {
    if (p->i != a->i && p->next->i != a->i && p->i != b->i && p->next->i != b->i && Intersects(p, p->next, a, b)) {
      return true;
    }
    p = p->next;
  } while (p != a);
  return false;
}

bool IsValidDiagonal(const Node* a, const Node* b) {
  return a->next->i != b->i && a->prev->i != b->i && !IntersectsPolygon(a, b) &&
         ((LocallyInside(a, b) && LocallyInside(b, a) && MiddleInside(a, b) &&
           (Area(a->prev, a, b->prev) != 0 || Area(a, b->prev, b) != 0)) ||
          (Equals(a, b) && Area(a->prev, a, a->next) > 0 && Area(b->prev, b, b->next) > 0));
}

// Twice the signed area of a ring (positive when counter-clockwise).
double TwiceRingArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t k = 0, n = ring.size(); k < n; ++k) twice += Cross(ring[k], ring[(k + 1) % n]);
  return twice;
}

void RemoveNode(Node* p) {
  p->next->prev = p->prev;
  p->prev->next = p->next;
}

class EarClipper {
 public:
  explicit EarClipper(std::vector<std::array<int, 3>>* triangles) : triangles_(triangles) {}

  Node* InsertNode(int i, const Vec2& p, Node* last) {
    Node& n = nodes_.emplace_back();
    n.i = i;
    n.x = p.x();
    n.y = p.y();
    if (last == nullptr) {
      n.prev = &n;
      n.next = &n;
    } else {
      n.next = last->next;
      n.prev = last;
      last->next->prev = &n;
      last->next = &n;
    }
    return &n;
  }

  // A ring as a linked list, counter-clockwise when `ccw`, else clockwise.
  Node* LinkedList(const std::vector<Vec2>& ring, int first_index, bool ccw) {
    Node* last = nullptr;
    const int n = static_cast<int>(ring.size());
    if (ccw == (TwiceRingArea(ring) > 0)) {
      for (int k = 0; k < n; ++k) last = InsertNode(first_index + k, ring[k], last);
    } else {
      for (int k = n - 1; k >= 0; --k) last = InsertNode(first_index + k, ring[k], last);
    }
    if (last != nullptr && Equals(last, last->next)) {
      RemoveNode(last);
      last = last->next;
    }
    return last;
  }

  // Drops duplicate and collinear points between start and end.
  Node* FilterPoints(Node* start, Node* end = nullptr) {
    if (start == nullptr) return start;
    if (end == nullptr) end = start;
    Node* p = start;
    bool again = false;
    do {
      again = false;
      if (!p->steiner && (Equals(p, p->next) || Area(p->prev, p, p->next) == 0)) {
        RemoveNode(p);
        p = end = p->prev;
        if (p == p->next) break;
        again = true;
      } else {
        p = p->next;
      }
    } while (again || p != end);
    return end;
  }

  void EarcutLinked(Node* ear, int pass) {
    if (ear == nullptr) return;
    Node* stop = ear;
    while (ear->prev != ear->next) {
      Node* prev = ear->prev;
      Node* next = ear->next;
      if (IsEar(ear)) {
        triangles_->push_back({prev->i, ear->i, next->i});
        RemoveNode(ear);
        ear = next->next;
        stop = next->next;
        continue;
      }
      ear = next;
      if (ear == stop) {
        if (pass == 0) {
          EarcutLinked(FilterPoints(ear), 1);
        } else if (pass == 1) {
          ear = CureLocalIntersections(FilterPoints(ear));
          EarcutLinked(ear, 2);
        } else {
          SplitEarcut(ear);
        }
        break;
      }
    }
  }

  Node* EliminateHoles(const Polygon2& polygon, Node* outer) {
    std::vector<Node*> queue;
    int first_index = static_cast<int>(polygon.outer.size());
    for (const auto& hole : polygon.holes) {
      Node* list = LinkedList(hole, first_index, /*ccw=*/false);
      first_index += static_cast<int>(hole.size());
      if (list == nullptr) continue;
      if (list == list->next) list->steiner = true;
      queue.push_back(GetLeftmost(list));
    }
    std::stable_sort(queue.begin(), queue.end(), [](const Node* a, const Node* b) { return a->x < b->x; });
    for (Node* hole : queue) outer = EliminateHole(hole, outer);
    return outer;
  }

 private:
  static bool IsEar(const Node* ear) {
    const Node* a = ear->prev;
    const Node* b = ear;
    const Node* c = ear->next;
    if (Area(a, b, c) >= 0) return false;  // reflex or degenerate
    const double x0 = std::min({a->x, b->x, c->x}), x1 = std::max({a->x, b->x, c->x});
    const double y0 = std::min({a->y, b->y, c->y}), y1 = std::max({a->y, b->y, c->y});
    const Node* p = c->next;
    while (p != a) {
      if (p->x >= x0 && p->x <= x1 && p->y >= y0 && p->y <= y1 &&
          PointInTriangle(a->x, a->y, b->x, b->y, c->x, c->y, p->x, p->y) && Area(p->prev, p, p->next) >= 0) {
        return false;
      }
      p = p->next;
    }
    return true;
  }

  Node* CureLocalIntersections(Node* start) {
    Node* p = start;
    do {
      Node* a = p->prev;
      Node* b = p->next->next;
      if (!Equals(a, b) && Intersects(a, p, p->next, b) && LocallyInside(a, b) && LocallyInside(b, a)) {
        triangles_->push_back({a->i, p->i, b->i});
        RemoveNode(p);
        RemoveNode(p->next);
        p = start = b;
      }
      p = p->next;
    } while (p != start);
    return FilterPoints(p);
  }

  void SplitEarcut(Node* start) {
    Node* a = start;
    do {
      Node* b = a->next->next;
      while (b != a->prev) {
        if (a->i != b->i && IsValidDiagonal(a, b)) {
          Node* c = SplitPolygon(a, b);
          a = FilterPoints(a, a->next);
          c = FilterPoints(c, c->next);
          EarcutLinked(a, 0);
          EarcutLinked(c, 0);
          return;
        }
        b = b->next;
      }
      a = a->next;
    } while (a != start);
  }

  // Joins a and b by a diagonal, splitting the ring in two; returns the copy
  // of b that starts the second ring.
  Node* SplitPolygon(Node* a, Node* b) {
    Node& a2 = nodes_.emplace_back(*a);
    Node& b2 = nodes_.emplace_back(*b);
    Node* an = a->next;
    Node* bp = b->prev;
    a->next = b;
    b->prev = a;
    a2.next = an;
    an->prev = &a2;
    b2.next = &a2;
    a2.prev = &b2;
    bp->next = &b2;
    b2.prev = bp;
    return &b2;
  }

  static Node* GetLeftmost(Node* start) {
    Node* p = start;
    Node* leftmost = start;
    do {
      if (p->x < leftmost->x || (p->x == leftmost->x && p->y < leftmost->y)) leftmost = p;
      p = p->next;
    } while (p != start);
    return leftmost;
  }

  static bool SectorContainsSector(const Node* m, const Node* p) {
    return Area(m->prev, m, p->prev) < 0 && Area(p->next, m, m->next) < 0;
  }

  // The outer vertex the hole's leftmost point is bridged to: the nearest
  // visible vertex towards -x (David Eberly's method).
  static Node* FindHoleBridge(const Node* hole, Node* outer) {
    Node* p = outer;
    const double hx = hole->x, hy = hole->y;
    double qx = -std::numeric_limits<double>::infinity();
    Node* m = nullptr;
    do {
      if (hy <= p->y && hy >= p->next->y && p->next->y != p->y) {
        const double x = p->x + (hy - p->y) * (p->next->x - p->x) / (p->next->y - p->y);
        if (x <= hx && x > qx) {
          qx = x;
          m = p->x < p->next->x ? p : p->next;
          if (x == hx) return m;  // the hole touches the outer ring
        }
      }
      p = p->next;
    } while (p != outer);
    if (m == nullptr) return nullptr;
    const Node* stop = m;
    const double mx = m->x, my = m->y;
    double tan_min = std::numeric_limits<double>::infinity();
    p = m;
    do {
      if (hx >= p->x && p->x >= mx && hx != p->x &&
          PointInTriangle(hy < my ? hx : qx, hy, mx, my, hy < my ? qx : hx, hy, p->x, p->y)) {
        const double tan = std::abs(hy - p->y) / (hx - p->x);
        if (LocallyInside(p, hole) &&
            (tan < tan_min || (tan == tan_min && (p->x > m->x || (p->x == m->x && SectorContainsSector(m, p)))))) {
          m = p;
          tan_min = tan;
        }
      }
      p = p->next;
    } while (p != stop);
    return m;
  }

  Node* EliminateHole(Node* hole, Node* outer) {
    Node* bridge = FindHoleBridge(hole, outer);
    if (bridge == nullptr) return outer;
    Node* bridge_reverse = SplitPolygon(bridge, hole);
    FilterPoints(bridge_reverse, bridge_reverse->next);
    return FilterPoints(bridge, bridge->next);
  }

  std::deque<Node> nodes_;  // stable addresses
  std::vector<std::array<int, 3>>* triangles_;
};

}  // namespace

std::vector<Vec2> PolygonVertices(const Polygon2& polygon) {
  std::vector<Vec2> vertices = polygon.outer;
  for (const auto& hole : polygon.holes) vertices.insert(vertices.end(), hole.begin(), hole.end());
  return vertices;
}

std::vector<std::array<int, 3>> TriangulatePolygon(const Polygon2& polygon) {
  std::vector<std::array<int, 3>> triangles;
  EarClipper clipper(&triangles);
  Node* outer = clipper.LinkedList(polygon.outer, 0, /*ccw=*/true);
  if (outer == nullptr || outer->next == outer->prev) return triangles;
  if (!polygon.holes.empty()) outer = clipper.EliminateHoles(polygon, outer);
  clipper.EarcutLinked(outer, 0);
  // Collinear runs (the two sides of a side opening) can leave triangles of
  // zero area; they cover nothing, so dropping them keeps the cover exact.
  const std::vector<Vec2> v = PolygonVertices(polygon);
  double extent = 0.0;
  for (const Vec2& p : v) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double min_twice_area = 1e-13 * std::max(1.0, extent * extent);
  std::erase_if(triangles, [&](const std::array<int, 3>& t) {
    return Cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]) <= min_twice_area;
  });
  return triangles;
}

}  // namespace hallway
