#include "solvers/results/variable_names.hpp"

#include <cctype>
#include <set>

namespace hydromech::solvers {

namespace {

constexpr size_t kMaxLength = 63;  // MATLAB's namelengthmax

/// The identifier before disambiguation.
std::string Identifier(const std::string& name) {
  std::string id;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80 && std::isalnum(c)) {
      if (id.empty() && !std::isalpha(c)) id = "x_";
      id += ch;
    } else if (!id.empty() && id.back() != '_') {
      id += '_';  // '_' itself, '.', '(', ')', ...: one separator
    }
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  if (id.empty()) return "x";
  if (id.size() > kMaxLength) id.resize(kMaxLength);
  return id;
}

}  // namespace

std::vector<std::string> VariableNames(const std::vector<std::string>& names) {
  std::set<std::string> taken = {"time", "meta",
                                 // MATLAB's iskeyword
                                 "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for",
                                 "function", "global", "if", "otherwise", "parfor", "persistent", "return", "spmd",
                                 "switch", "try", "while"};
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const std::string base = Identifier(name);
    std::string id = base;
    for (int k = 2; taken.count(id) != 0; ++k) {
      const std::string suffix = std::to_string(k);
      id = base.substr(0, kMaxLength - suffix.size() - 1);
      id.append("_").append(suffix);
    }
    taken.insert(id);
    out.push_back(id);
  }
  return out;
}

}  // namespace hydromech::solvers
