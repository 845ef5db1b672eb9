#include "core/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace hydromech::core {

int EditDistance(std::string_view a, std::string_view b) {
  const auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = same(a[i - 1], b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  if (word.empty()) return "";
  const int limit = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
  int best = limit + 1;
  std::vector<std::string> found;
  for (const std::string& c : candidates) {
    if (c == word) continue;
    int dist = EditDistance(word, c);
    if (const size_t dot = c.rfind('.'); dot != std::string::npos && word.find('.') == std::string::npos) {
      dist = std::min(dist, EditDistance(word, std::string_view(c).substr(dot + 1)));
    }
    if (dist < best) {
      best = dist;
      found.clear();
    }
    if (dist == best && found.size() < 3) found.push_back(c);
  }
  if (found.empty()) return "";
  std::string out = " (did you mean '" + found[0] + "'";
  for (size_t k = 1; k < found.size(); ++k) out += (k + 1 == found.size() ? " or '" : ", '") + found[k] + "'";
  return out + "?)";
}

}  // namespace hydromech::core
