#pragma once
/// @file map_identity.hpp
/// What identifies a map without its file, so a trained model (SVM-LNS, Neural-LNS) can refuse
/// a map it was not trained on.

#include <cstdint>
#include <string>

#include "lnslab/base/status.hpp"
#include "lnslab/search/grid.hpp"

namespace lnslab {

/// A map's size, free cells and a hash of its obstacle layout.
struct MapIdentity {
    std::string name;  ///< file name without extension, e.g. "den520d"
    int width = 0;
    int height = 0;
    int free_cells = 0;
    std::uint64_t hash = 0;  ///< 64-bit FNV-1a of the row-major passability flags

    /// The identity of `grid`, called `name`.
    static MapIdentity of(const Grid& grid, std::string name);
};

/// OK when `trained` (a model's training map) is `grid`'s map (same size and obstacles), else a
/// message naming the trained map and what differs.
Status check_map_identity(const MapIdentity& trained, const Grid& grid);

}  // namespace lnslab
