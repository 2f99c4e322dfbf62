// Process resources for the subcommands: the --memory-limit option (an address-space
// limit, so that allocation fails with std::bad_alloc or the kernel's memory_limit error
// and quasar exits 1 with "memory limit reached" instead of meeting the OOM killer) and
// the peak memory reported as memory_mb in --json.
#pragma once

#include <cstdint>
#include <string>

#include "common/limits.hpp"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace quasar::cli {

/// The resource limits of every subcommand that does long work, registered once
/// (add_limit_options) so that each option has one meaning everywhere.
struct LimitArgs {
  std::string timeout;                ///< --timeout as written (parse_timeout); "" = not given
  std::uint64_t memory_limit_mb = 0;  ///< --memory-limit; 0 = none
  std::uint64_t node_limit = 0;       ///< --node-limit; 0 = none
};

/// Registers --timeout and --memory-limit on `app` (and --node-limit when `node_limit`).
void add_limit_options(CLI::App* app, LimitArgs& args, bool node_limit);

/// Applies --memory-limit and returns the --timeout deadline (none when not given).
/// Throws Error(usage) for a bad --timeout (common/limits.hpp: parse_timeout).
Deadline apply_limits(const LimitArgs& args, const CLI::App& app);

/// A CLI11 check: the option's text is a decimal integer in [lo, hi], digits only (no
/// sign, no blank, no exponent), so that "-1" never wraps and "" is never 0.
CLI::Validator integer_range(std::uint64_t lo, std::uint64_t hi);

/// Caps the process's address space at `mb` MiB (0 = leave it). Throws Error(usage) if
/// the limit is below what the process already uses, or cannot be set. Under
/// AddressSanitizer (whose shadow memory reserves terabytes of address space) the cap is
/// `mb` MiB beyond the address space in use at the call.
void apply_memory_limit(std::uint64_t mb);

/// Peak resident memory of the process so far, in MiB.
double peak_memory_mb();

}  // namespace quasar::cli
