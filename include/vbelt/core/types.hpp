// vbeltcore — small plain value types shared by every stage.
#pragma once

#include <cmath>

namespace vbelt {

/// A point or vector in the drive plane [m]. Plain data, no Eigen dependency
/// so that widely included headers stay light.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the cross product a × b.
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
/// a rotated by +90° (counter-clockwise).
inline Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

}  // namespace vbelt
