#pragma once

namespace sph {
inline constexpr const char* kVersion = "0.1.0";
}
