#pragma once
/// @file
/// Which leg: the stance and swing sides of the gait.

namespace soccerbiped {

enum class Side { kLeft = 0, kRight = 1 };
inline Side other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
inline int index_of(Side s) { return static_cast<int>(s); }

}  // namespace soccerbiped
