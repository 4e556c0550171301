// moorsim: version.
#pragma once

namespace moorsim {
/// Library version, "major.minor.patch".
inline constexpr const char* kVersion = "0.1.0";
}  // namespace moorsim
