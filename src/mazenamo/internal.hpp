// Helpers shared by the files of src/mazenamo; not part of the public API.
#pragma once

#include <string>

namespace flax::mazenamo {

// Drawing geometry in fractions of a cell, shared by the cairo renderer and the HTML player so
// that both draw the same picture.
inline constexpr double kHeavyInset = 0.10;
inline constexpr double kLightInset = 0.28;
inline constexpr double kStackedLightInset = 0.30;  // drawn raised up-left by kStackLift
inline constexpr double kStackLift = 0.08;
inline constexpr double kHeldBoxHalf = 0.12;

// The whole file; FlaxError(kBadInput) when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes `contents` to `path`; FlaxError(kBadInput) when that fails.
void write_text_file(const std::string& path, const std::string& contents);

}  // namespace flax::mazenamo
