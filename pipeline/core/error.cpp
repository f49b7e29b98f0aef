#include "pipeline/core/error.h"

namespace aff {

std::string withContext(const std::string& context, const std::string& message) {
  if (context.empty() || message.rfind(context, 0) == 0) return message;
  return context + ": " + message;
}

}  // namespace aff
