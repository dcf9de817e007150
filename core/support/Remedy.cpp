#include "core/support/Remedy.hpp"

#include <atomic>

namespace asmplan {

namespace {
std::atomic<RemedyWording> wording_{nullptr};
}

void setRemedyWording(RemedyWording wording) { wording_.store(wording); }

std::string remedyMeans(Remedy remedy, const std::string& subject) {
  const RemedyWording w = wording_.load();
  return w ? w(remedy, subject) : std::string();
}

std::string remedyClause(Remedy remedy, const std::string& before, const std::string& after,
                         const std::string& subject) {
  const std::string means = remedyMeans(remedy, subject);
  return means.empty() ? means : before + means + after;
}

}  // namespace asmplan
