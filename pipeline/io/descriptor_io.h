// The descriptor files that cross stage boundaries: a pair's trained descriptor (`<pair>.desc`,
// written by train.interaction) and the agglomerated descriptor (`agglomerated_<e>.bin`, written by
// agglomerate.descriptors). Both are versioned little-endian binaries with an 8-byte magic; the
// readers check the magic, the version, every count against the file's size and every value
// (finite, weights in [0, 1], ranges consistent), so a damaged or hand-edited file is a clear error
// naming the file and the field, never a silently wrong score or a hang later.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "pipeline/core/descriptor.h"

namespace aff {

/// The format versions this build writes and reads.
constexpr std::uint32_t kDescriptorVersion = 2;
constexpr std::uint32_t kAgglomeratedVersion = 3;  // 3: each pair's trained weights

void writeDescriptor(const std::filesystem::path& path, const Descriptor& d);
/// Throws aff::Error "<file>: ..." for a wrong magic, another version, a size that does not match
/// the counts, or a value out of range (the message names the field).
Descriptor readDescriptor(const std::filesystem::path& path);

void writeAgglomerated(const std::filesystem::path& path, const AgglomeratedDescriptor& d);
/// Throws aff::Error "<file>: ..." as readDescriptor does, and for kept keypoints that name a pair or
/// orientation not listed, centroid ranges that do not tile the kept keypoints, normalisers that
/// are not the sums of their kept keypoints' weights, or a pair that keeps more keypoints (or more
/// weight) in an orientation than its trained weights hold.
AgglomeratedDescriptor readAgglomerated(const std::filesystem::path& path);

/// The item (and file stem) name of the agglomerated descriptor of cell size `cellSize` metres:
/// "agglomerated_0.0100". The one place this name is made; cellSizeOfAgglomeratedName reads it.
std::string agglomeratedName(double cellSize);
/// The cell size in an agglomeratedName(), or nothing for any other name.
std::optional<double> cellSizeOfAgglomeratedName(const std::string& name);

}  // namespace aff
