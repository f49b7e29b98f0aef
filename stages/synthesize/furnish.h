// Furnishing a synthetic room with furniture no pair was trained on (synthesize.scenes'
// `furniture: unseen`): real catalogue models of each kind (configs/furniture/, built by an
// assets.objects stage), placed on the floor or hung on a wall, with the places each affords as
// its model's regions (seats, tops, boards, bars, basins, saddles) in the room's ground truth.
#pragma once

#include <cstddef>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "pipeline/core/furniture.h"
#include "stages/synthesize/room.h"

namespace aff {

/// A furniture model and its mesh (object frame).
struct FurnitureEntry {
  FurnitureModel model;
  Mesh mesh;
};
/// Furniture models by kind, each kind's sorted by name.
using FurnitureLibrary = std::map<std::string, std::vector<FurnitureEntry>>;

/// The kinds of furniture a room of `roomKind` holds with unseen furniture, in placing order.
const std::vector<std::string>& unseenPieces(const std::string& roomKind);

/// Furnishes `room` (its kind, size and walls set) with the library's models: each piece of
/// unseenPieces() is the model of its kind turned to by `ordinal` (the room's number among the
/// rooms of its kind, so that a benchmark's rooms go through every model), placed by rejection
/// sampling (free-standing pieces turned by a random quarter turn, the others with their back, +y,
/// to a random wall; wall pieces at their mount height), 30 cm from the other pieces' footprints.
/// A kind the library lacks, or a piece that finds no place in 200 tries, is left out. Adds the
/// pieces to room.placed and their regions, in the room frame, to room.surfaces.
void furnishUnseen(Room& room, const FurnitureLibrary& library, std::size_t ordinal, std::mt19937_64& rng);

/// `region` (object frame) of `model` posed by `pose` (a turn about +Z and a translation) as a
/// room surface: its box in the room frame, its height (a surface's, a bar's axis, a basin's floor).
RoomSurface regionInRoom(const AffordedRegion& region, const FurnitureModel& model, const Mat4d& pose);

}  // namespace aff
