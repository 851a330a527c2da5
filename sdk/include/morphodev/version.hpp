#pragma once

/// @file
/// Version numbers of morphodev and of the plugin ABI.

namespace morphodev {

/// The morphodev release, recorded in every result folder.
inline constexpr const char* kVersion = "0.1.0";

/// Version of the binary interface between core and plugins. A plugin built against another
/// value is refused by the loader before any of its code runs. Bump on any change to the SDK
/// headers that alters layouts or virtual tables: the layout record (morphodev/layout.hpp)
/// catches a changed size or alignment the number missed, but not a changed virtual table.
/// 2: plugins export a layout record.
inline constexpr int kAbiVersion = 2;

}  // namespace morphodev
