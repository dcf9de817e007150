#include "core/support/ClosestName.hpp"

#include <algorithm>
#include <cctype>

namespace asmplan {

int editDistance(const std::string& a, const std::string& b) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  const std::size_t n = a.size(), m = b.size();
  // Rows i-2, i-1 and i of the optimal-string-alignment table.
  std::vector<int> before(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= m; ++j) {
      int d = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1])) d = std::min(d, before[j - 2] + 1);
      cur[j] = d;
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::string closestName(const std::string& word, const std::vector<std::string>& known) {
  if (word.empty()) return "";
  const int allowed = std::clamp(static_cast<int>(word.size()) / 3, 1, 3);
  std::string best;
  int bestDistance = allowed + 1;
  for (const auto& k : known) {
    const int d = editDistance(word, k);
    if (d < bestDistance) {
      best = k;
      bestDistance = d;
    }
  }
  if (!best.empty()) return best;
  if (word.size() >= 3)
    for (const auto& k : known)
      if (k.size() > word.size() && editDistance(word, k.substr(0, word.size())) == 0) return k;
  return "";
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& known) {
  const std::string c = closestName(word, known);
  return c.empty() ? "" : " (did you mean \"" + c + "\"?)";
}

}  // namespace asmplan
