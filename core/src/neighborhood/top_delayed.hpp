#pragma once
// The most delayed agents, which ADDRESS and TACKLE choose their walks' start agents among.

#include <span>
#include <vector>

#include "lnslab/base/options.hpp"

namespace lnslab {

/// The option both read: how many of the most delayed agents are candidates.
inline constexpr OptionSpec kTopKOption{"top-k", OptionType::kInteger, "32",
                                        "ADDRESS, TACKLE, Contextual's tackle pairs: start agents are chosen among the K most delayed", 1.0, 1e4};

/// Fills `top` with the (at most) `k` agents of greatest delay, most delayed first, ties to the
/// lower id. Agents without delay are left out: a walk from them cannot shorten their paths.
/// `top` holds every delayed agent on the way, so a capacity of the agent count allocates nothing.
void top_delayed_agents(std::span<const int> delays, int k, std::vector<int>& top);

}  // namespace lnslab
