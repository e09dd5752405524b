// Memory budgets for the tools, and numbers written for people.
//
// A pack or a render holds its whole working set in memory (the summed-area table, the
// rendered means). Both compute what they will need from the header alone and compare it with
// a budget before allocating, so a 155-byte file claiming 13000x13000 texels fails in
// milliseconds with a message instead of after seconds of zero-filling gigabytes.
#pragma once

#include <cstdint>
#include <string>

namespace areal::packer {

/// Bytes a new allocation can get without swapping: /proc/meminfo's MemAvailable, capped by
/// the cgroup v2 limit (memory.max - memory.current) when one is set. 0 if unknown.
std::uint64_t available_memory_bytes() noexcept;

/// The budget a job runs under: `requested` when non-zero, else available_memory_bytes()
/// (or, if that is unknown, unlimited: UINT64_MAX).
std::uint64_t memory_budget(std::uint64_t requested) noexcept;

/// "1.50 KiB (1536 bytes)", "17 bytes": binary units to three significant digits, then
/// the exact count (a limit compared with it is exact).
std::string format_bytes(std::uint64_t bytes);

/// A double for a message: "%.6g" ("3.4e+38", "0.5"), never a 39-digit %f expansion.
std::string format_number(double value);

/// Throws PackError saying that `what` needs `needed` bytes, more than the budget, and which
/// option (`option`, e.g. "--max-memory") sets the budget, when needed > budget.
void check_memory(const std::string& what, std::uint64_t needed, std::uint64_t requested_budget,
                  const char* option);

/// The PackError for a std::bad_alloc caught while allocating `bytes` for `what`.
[[noreturn]] void throw_out_of_memory(const std::string& what, std::uint64_t bytes,
                                      const char* option);

}  // namespace areal::packer
