// Rectangles with a pose, and the segment and overlap tests the abstraction relies on.
//
// Every test works in the rectangle's own frame (rotate the other shape into it), so a rotated
// rack is tested exactly, not by its bounding box.
#include <algorithm>
#include <cmath>

#include "flax/scene.hpp"
#include "scene/internal.hpp"

namespace flax::scene {

namespace {

Vec2 to_local(const Rect& rect, Vec2 p) {
  const double c = std::cos(rect.yaw), s = std::sin(rect.yaw);
  const double dx = p.x - rect.center.x, dy = p.y - rect.center.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// The half-widths of the projection of a rect onto a unit axis, and its centre's projection.
void project(const Rect& rect, Vec2 axis, double* mid, double* half) {
  const double c = std::cos(rect.yaw), s = std::sin(rect.yaw);
  *mid = rect.center.x * axis.x + rect.center.y * axis.y;
  *half = 0.5 * rect.size.x * std::abs(c * axis.x + s * axis.y) +
          0.5 * rect.size.y * std::abs(-s * axis.x + c * axis.y);
}

}  // namespace

std::vector<Vec2> Rect::corners() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hx = size.x / 2, hy = size.y / 2;
  const double lx[4] = {-hx, hx, hx, -hx}, ly[4] = {-hy, -hy, hy, hy};
  std::vector<Vec2> out(4);
  for (int i = 0; i < 4; ++i) {
    out[i] = {center.x + c * lx[i] - s * ly[i], center.y + s * lx[i] + c * ly[i]};
  }
  return out;
}

Vec2 Rect::aabb_min() const {
  Vec2 m{1e300, 1e300};
  for (Vec2 p : corners()) m = {std::min(m.x, p.x), std::min(m.y, p.y)};
  return m;
}

Vec2 Rect::aabb_max() const {
  Vec2 m{-1e300, -1e300};
  for (Vec2 p : corners()) m = {std::max(m.x, p.x), std::max(m.y, p.y)};
  return m;
}

bool Rect::contains(Vec2 point, double margin) const {
  Vec2 l = to_local(*this, point);
  return std::abs(l.x) <= size.x / 2 + margin && std::abs(l.y) <= size.y / 2 + margin;
}

double distance_to_rect(Vec2 p, const Rect& rect) {
  Vec2 l = to_local(rect, p);
  const double dx = std::max(0.0, std::abs(l.x) - rect.size.x / 2);
  const double dy = std::max(0.0, std::abs(l.y) - rect.size.y / 2);
  return std::hypot(dx, dy);
}

bool rects_overlap(const Rect& a, const Rect& b, double tolerance) {
  // Separating axes: the two axes of each rectangle.
  const Rect* rects[2] = {&a, &b};
  for (const Rect* r : rects) {
    const double c = std::cos(r->yaw), s = std::sin(r->yaw);
    const Vec2 axes[2] = {{c, s}, {-s, c}};
    for (Vec2 axis : axes) {
      double ma, ha, mb, hb;
      project(a, axis, &ma, &ha);
      project(b, axis, &mb, &hb);
      if (std::abs(ma - mb) >= ha + hb - tolerance) return false;
    }
  }
  return true;
}

bool segment_crosses_rect(Vec2 a, Vec2 b, const Rect& rect) {
  // Liang-Barsky clipping in the rect's frame, against the rect shrunk by a hair so that a
  // segment grazing an edge or a corner does not count as crossing.
  const double shrink = 1e-9 * (1 + std::max(rect.size.x, rect.size.y));
  const double hx = rect.size.x / 2 - shrink, hy = rect.size.y / 2 - shrink;
  if (hx <= 0 || hy <= 0) return false;
  Vec2 p = to_local(rect, a), q = to_local(rect, b);
  const double dx = q.x - p.x, dy = q.y - p.y;
  double t0 = 0, t1 = 1;
  const double pp[4] = {-dx, dx, -dy, dy};
  const double qq[4] = {p.x + hx, hx - p.x, p.y + hy, hy - p.y};
  for (int i = 0; i < 4; ++i) {
    if (pp[i] == 0) {
      if (qq[i] < 0) return false;
      continue;
    }
    const double t = qq[i] / pp[i];
    if (pp[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return t1 - t0 > 1e-12;
}

std::optional<Direction> neighbour_direction(Vec2 from, Vec2 to, double radius) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double d = std::hypot(dx, dy);
  if (d < 1e-9 * radius || d >= kLongReach * radius) return std::nullopt;
  const bool horizontal = std::abs(dx) >= std::abs(dy);
  if (d >= kReach * radius) {
    // The longer reach only close to an axis.
    const double off = horizontal ? std::abs(dy) / std::abs(dx) : std::abs(dx) / std::abs(dy);
    if (off > std::tan(kLongConeDegrees * M_PI / 180.0)) return std::nullopt;
  }
  if (horizontal) return dx > 0 ? Direction::kRight : Direction::kLeft;
  return dy > 0 ? Direction::kUp : Direction::kDown;
}

const char* to_string(Direction direction) {
  switch (direction) {
    case Direction::kUp:
      return "up";
    case Direction::kRight:
      return "right";
    case Direction::kDown:
      return "down";
    case Direction::kLeft:
      return "left";
  }
  return "up";
}

const char* to_string(PositionKind kind) {
  switch (kind) {
    case PositionKind::kObstacle:
      return "obstacle";
    case PositionKind::kRobot:
      return "robot";
    case PositionKind::kGoal:
      return "goal";
    case PositionKind::kSteppingStone:
      return "stepping-stone";
  }
  return "stepping-stone";
}

double direction_yaw(Direction direction) {
  switch (direction) {
    case Direction::kRight:
      return 0;
    case Direction::kUp:
      return M_PI / 2;
    case Direction::kLeft:
      return M_PI;
    case Direction::kDown:
      return -M_PI / 2;
  }
  return 0;
}

Direction yaw_direction(double yaw) {
  double a = std::remainder(yaw, 2 * M_PI);  // (-pi, pi]
  if (a > -M_PI / 4 && a <= M_PI / 4) return Direction::kRight;
  if (a > M_PI / 4 && a <= 3 * M_PI / 4) return Direction::kUp;
  if (a > -3 * M_PI / 4 && a <= -M_PI / 4) return Direction::kDown;
  return Direction::kLeft;
}

}  // namespace flax::scene
