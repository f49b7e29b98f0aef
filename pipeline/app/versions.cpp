#include "pipeline/app/versions.h"

#include <CGAL/version.h>
#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <fmt/core.h>
#include <openvdb/version.h>
#include <spdlog/version.h>
#include <tbb/version.h>
#include <xxhash.h>
#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#define AFF_STR2(x) #x
#define AFF_STR(x) AFF_STR2(x)

namespace aff {

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  auto dotted = [](int a, int b, int c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return {
      {"cgal", AFF_STR(CGAL_VERSION)},
      {"cli11", CLI11_VERSION},
      {"eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"embree", RTC_VERSION_STRING},
      {"fmt", dotted(FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
      {"openimageio", OIIO_VERSION_STRING},
      {"openvdb", OPENVDB_LIBRARY_VERSION_STRING},
      {"spdlog", dotted(SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH)},
      {"tbb", TBB_VERSION_STRING},
      {"xxhash", dotted(XXH_VERSION_MAJOR, XXH_VERSION_MINOR, XXH_VERSION_RELEASE)},
      {"yaml-cpp", AFF_YAML_CPP_VERSION},
  };
}

}  // namespace aff
