#include "pipeline/core/prediction.h"

#include <algorithm>

namespace aff {

std::string queryObjectOf(const std::string& pair, const std::string& category) {
  return pair.size() > category.size() + 1 && pair.compare(0, category.size() + 1, category + "-") == 0
             ? pair.substr(category.size() + 1)
             : pair;
}

const std::vector<std::string>& affordanceCategories() {
  static const std::vector<std::string> names = {"Fill", "Hang", "Place", "Ride", "Sit"};
  return names;
}

bool isAffordanceCategory(const std::string& name) {
  const auto& names = affordanceCategories();
  return std::find(names.begin(), names.end(), name) != names.end();
}

Rgba8 categoryColour(const std::string& category) {
  static const std::map<std::string, Rgba8> colours = {{"Place", {40, 170, 60, 255}},
                                                       {"Hang", {240, 140, 20, 255}},
                                                       {"Fill", {30, 110, 230, 255}},
                                                       {"Sit", {210, 40, 40, 255}},
                                                       {"Ride", {150, 60, 200, 255}}};
  const auto it = colours.find(category);
  return it == colours.end() ? Rgba8{255, 255, 0, 255} : it->second;
}

}  // namespace aff
