#include "lnslab/learn/map_identity.hpp"

namespace lnslab {

MapIdentity MapIdentity::of(const Grid& grid, std::string name) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a
    for (const std::uint8_t cell : grid.passability()) {
        hash ^= cell;
        hash *= 0x100000001b3ULL;
    }
    return {std::move(name), grid.width(), grid.height(), grid.free_cell_count(), hash};
}

Status check_map_identity(const MapIdentity& trained, const Grid& grid) {
    const MapIdentity here = MapIdentity::of(grid, "");
    const std::string size = std::to_string(trained.width) + "x" + std::to_string(trained.height);
    if (trained.width != here.width || trained.height != here.height) {
        return Status::error("the model was trained on map '" + trained.name + "' (" + size + "), not on this " +
                             std::to_string(here.width) + "x" + std::to_string(here.height) + " map");
    }
    if (trained.free_cells != here.free_cells || trained.hash != here.hash) {
        return Status::error("the model was trained on map '" + trained.name + "' (" + size +
                             "), whose obstacles differ from this map's");
    }
    return Status::ok();
}

}  // namespace lnslab
