// Numeric constants shared by the CPU-side code (one definition: the unity build
// compiles several sources in one translation unit, where per-file copies collide).
#pragma once

namespace vkphong {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace vkphong
