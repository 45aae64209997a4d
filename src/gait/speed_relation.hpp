// Step timing from walking speed: the stride time people choose at a speed (Grieve 1968), scaled
// to a body's height by dynamic similarity. Pure arithmetic; SI units.
#pragma once

namespace armswing::gait {

// Height of the adults behind the stride-time table, m: the height at which its step at 1.33 m/s
// is the textbook 0.4 × body height.
inline constexpr double kStrideTableHeight_m = 1.73;

// Stride time (two steps), s, that an adult of height_m chooses at speed_mps. Grieve's stride
// times (1.39 / 1.22 / 1.04 / 0.99 / 0.93 s at 0.8 / 1.0 / 1.33 / 1.45 / 1.6 m/s), linear between
// the table's speeds and extended linearly beyond them, for a body of kStrideTableHeight_m; other
// heights walk at the same Froude number v²/(g h): T(v, h) = √(h/h₀)·T₀(v·√(h₀/h)).
double strideTimeForSpeed(double speed_mps, double height_m) noexcept;

}  // namespace armswing::gait
