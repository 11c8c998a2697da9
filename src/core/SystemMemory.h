#pragma once
// How much memory the machine can give a new run: MemAvailable of
// /proc/meminfo (the kernel's estimate of what can be allocated without
// swapping), for the memory check before a run allocates its box.
#include <cstdint>
#include <string>

namespace clogsim {

/// MemAvailable in bytes, or 0 when it cannot be read (not Linux, no /proc).
std::uint64_t availableMemoryBytes();
/// MemAvailable in bytes from the text of a /proc/meminfo file (0 if absent).
std::uint64_t parseMemAvailable(const std::string& meminfo);
/// "48 GB", "3.5 GB", "120 MB": a byte count for messages.
std::string formatBytes(double bytes);

}  // namespace clogsim
