// Helpers shared by the scene room's files; not part of the public API.
#pragma once

#include <string>

#include "flax/scene.hpp"

namespace flax::scene {

double distance_to_rect(Vec2 p, const Rect& rect);
// Interiors overlap by more than `tolerance` along every separating axis.
bool rects_overlap(const Rect& a, const Rect& b, double tolerance);
double direction_yaw(Direction direction);
Direction yaw_direction(double yaw);

// "file: $.path: reason" as a bad-input error.
[[noreturn]] inline void scene_error(const std::string& file, const std::string& path,
                                     const std::string& reason) {
  throw FlaxError(ExitCode::kBadInput, file + ": " + path + ": " + reason);
}

}  // namespace flax::scene
