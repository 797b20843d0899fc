#pragma once
// EpisodeResult as the JSON object `ajar run --json` prints.
#include <nlohmann/json.hpp>

#include "ajar/sim/episode.h"

namespace ajar::bench {

nlohmann::json ToJson(const sim::EpisodeResult& result);

}  // namespace ajar::bench
