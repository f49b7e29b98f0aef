#include "pipeline/engine/stage.h"

#include <algorithm>
#include <map>

#include "pipeline/core/error.h"
#include "pipeline/engine/log.h"

namespace aff {
namespace fs = std::filesystem;

void StageCheck::error(const std::string& option, const std::string& message) {
  SourceLoc loc = options_.locationOf(option);
  if (loc.file.empty()) loc = stageLoc_;
  diag_.error(loc, context_ + ": options." + option + ": " + message);
}

void StageCheck::inputError(const std::string& message) { diag_.error(stageLoc_, context_ + ": inputs: " + message); }

void StageCheck::requireInputs(const std::string& stageType, const std::vector<std::string>& exactlyOne,
                               const std::vector<std::string>& optional) {
  std::map<std::string, int> count;
  std::string allowed;
  for (const auto* list : {&exactlyOne, &optional})
    for (const auto& t : *list) allowed += (allowed.empty() ? "" : ", ") + t;
  for (const auto& t : inputTypes_) {
    if (std::find(exactlyOne.begin(), exactlyOne.end(), t) == exactlyOne.end() &&
        std::find(optional.begin(), optional.end(), t) == optional.end())
      inputError("a " + t + " stage is not an input of " + stageType + " (allowed: " + allowed + ")");
    ++count[t];
  }
  for (const auto& t : exactlyOne)
    if (count[t] != 1) inputError("needs exactly one " + t + " input (got " + std::to_string(count[t]) + ")");
}

StageContext::StageContext(Settings settings, Manifest& manifest) : s_(std::move(settings)), manifest_(manifest) {}

const StageResult& StageContext::inputOfType(const std::string& type) const {
  for (const auto& in : s_.inputs)
    if (in.type == type) return in;
  throw Error("no " + type + " input");
}

Hasher StageContext::keyFor(const std::string& item) const {
  Hasher h;
  h.text(s_.stageKey).text(item);
  return h;
}

bool StageContext::reuse(const std::string& item, const std::string& key) {
  if (s_.force) return false;
  const auto old = manifest_.item(s_.tag, item);
  if (!old || !old->ok() || old->key != key) return false;
  // Intact means the same bytes: the size first (cheap), then the content hash recorded when it was
  // written (xxHash reads ~5 GB/s here, little next to the work it saves), so a file changed in place,
  // even to the same size, is redone rather than built upon.
  const Intactness intact = checkIntact(*old, s_.runDir);
  if (!intact.intact) {
    if (intact.contentChanged) log::warn("[" + s_.tag + "] " + item + ": " + intact.what + "; redoing");
    return false;
  }
  ItemRecord r = *old;
  r.status = ItemStatus::Reused;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_[item] = r;
  }
  log::info("[" + s_.tag + "] " + item + ": unchanged, skipped");
  return true;
}

void StageContext::done(const std::string& item, const std::string& key,
                        const std::vector<std::pair<std::string, fs::path>>& files) {
  ItemRecord r;
  r.name = item;
  r.key = key;
  r.status = ItemStatus::Done;
  for (const auto& [role, path] : files) {
    FileRecord f;
    f.role = role;
    f.path = fs::relative(path, s_.runDir).generic_string();
    f.hash = hashFile(path);
    f.bytes = fs::file_size(path);
    r.files.push_back(std::move(f));
  }
  // A file the item's previous result listed and this one does not (the close-up of a category no
  // longer assigned) would stay beside the new files looking current: it goes, if it is the stage's.
  if (const auto old = manifest_.item(s_.tag, item)) {
    const std::string own = fs::relative(dir(), s_.runDir).generic_string() + "/";
    for (const auto& f : old->files) {
      const bool kept =
          std::any_of(r.files.begin(), r.files.end(), [&](const FileRecord& n) { return n.path == f.path; });
      std::error_code ec;
      if (!kept && f.path.rfind(own, 0) == 0 && fs::remove(s_.runDir / f.path, ec))
        log::info("[" + s_.tag + "] " + item + ": removed " + f.path + ", which its new result does not have");
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_[item] = r;
  }
  manifest_.putItem(s_.tag, s_.type, r);
}

void StageContext::fail(const std::string& item, const std::string& message) {
  ItemRecord r;
  r.name = item;
  r.status = ItemStatus::Failed;
  r.message = message;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_[item] = r;
  }
  log::error("[" + s_.tag + "] " + item + ": " + message);
  try {
    manifest_.putItem(s_.tag, s_.type, r);
  } catch (const std::exception& e) {
    // The failure is already recorded for this run; a manifest that cannot be saved is reported, and
    // the next save (or the next run) tries again.
    log::error(e.what());
  }
}

void StageContext::guard(const std::string& item, const std::function<void()>& work) {
  try {
    work();
  } catch (const Error& e) {
    fail(item, e.what());
  } catch (const std::bad_alloc&) {
    fail(item, "out of memory");
  } catch (const std::exception& e) {
    fail(item, std::string("internal error: ") + e.what());
  }
}

std::vector<ItemRecord> StageContext::items() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ItemRecord> out;
  for (const auto& [name, r] : items_) out.push_back(r);
  return out;
}

std::size_t StageContext::countWith(ItemStatus status) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& [name, r] : items_) n += r.status == status;
  return n;
}

void Stage::bind(std::string tag, std::string type) {
  tag_ = std::move(tag);
  type_ = std::move(type);
}

void Stage::execute(StageContext& ctx) {
  try {
    process(ctx);
  } catch (const Error& e) {
    throw Error(withContext("stage '" + tag_ + "'", e.what()));
  }
}

void Stage::info(const std::string& m) const { log::info("[" + tag_ + "] " + m); }
void Stage::warn(const std::string& m) const { log::warn("[" + tag_ + "] " + m); }
void Stage::debug(const std::string& m) const { log::debug("[" + tag_ + "] " + m); }

}  // namespace aff
