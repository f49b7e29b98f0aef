// `<scene>.json` of render.scenes: the RenderSummary of one scene (keys sorted, two-space indent),
// read by report.figures for the images it shows.
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/render_summary.h"

namespace aff {

/// The JSON text (with a final newline).
std::string formatRenderSummary(const RenderSummary& s);
void writeRenderSummary(const std::filesystem::path& path, const RenderSummary& s);
/// Throws aff::Error "<file>: <key path>: ..." for text that is not JSON, a missing key or a value of the wrong kind.
RenderSummary parseRenderSummary(const std::string& text, const std::string& name);
RenderSummary readRenderSummary(const std::filesystem::path& path);

}  // namespace aff
