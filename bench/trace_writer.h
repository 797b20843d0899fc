#pragma once
// The trace writer moved to sim (ajar/sim/trace_writer.h) so that ajar::testing writes the same
// traces as `ajar run --trace`; this name stays for bench's code.
#include "ajar/sim/trace_writer.h"

namespace ajar::bench {
using sim::TraceWriter;
}  // namespace ajar::bench
