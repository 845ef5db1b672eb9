#include "solvers/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace hydromech::solvers {

PendingPath::PendingPath(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {}

PendingPath::~PendingPath() {
  if (!committed_) std::remove(tmp_.c_str());
}

void PendingPath::Commit() {
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  committed_ = true;
}

AtomicFile::AtomicFile(std::string path) : pending_(std::move(path)) {
  file_ = std::fopen(pending_.tmp().c_str(), "wb");
  if (file_ == nullptr) throw core::InputError("cannot write " + pending_.path() + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void AtomicFile::Commit() {
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw std::runtime_error("cannot write " + pending_.path() + ": " + std::strerror(errno));
  pending_.Commit();
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string HeaderCell(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

std::string CsvHeader(const std::vector<std::string>& names, const std::vector<std::string>& units) {
  std::string line = "time [s]";
  for (size_t k = 0; k < names.size(); ++k) line.append(",").append(HeaderCell(names[k], k < units.size() ? units[k] : ""));
  return line + "\n";
}

std::string CsvRow(double t, const double* values, size_t count) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  std::string line = buf;
  for (size_t k = 0; k < count; ++k) {
    std::snprintf(buf, sizeof buf, ",%.12g", values[k]);
    line += buf;
  }
  return line + "\n";
}

std::pair<std::string, std::string> SplitHeaderCell(const std::string& cell) {
  const size_t open = cell.rfind(" [");
  if (open == std::string::npos || cell.empty() || cell.back() != ']') return {cell, ""};
  return {cell.substr(0, open), cell.substr(open + 2, cell.size() - open - 3)};
}

Series ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError("cannot read " + path + ": " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line)) throw core::InputError(path + ": empty file");
  Series csv;
  std::stringstream header(line);
  std::string cell;
  for (int k = 0; std::getline(header, cell, ','); ++k) {
    const auto [name, unit] = SplitHeaderCell(cell);
    if (k == 0 && name != "time") throw core::InputError(path + ":1: the first column must be \"time\", got \"" + cell + "\"");
    if (k > 0) csv.names.push_back(name), csv.units.push_back(unit);
  }
  csv.columns.assign(csv.names.size(), {});
  for (long row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::stringstream cells(line);
    std::vector<double> v;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      v.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str() || *end != '\0') {
        throw core::InputError(path + ":" + std::to_string(row) + ": not a number: \"" + cell + "\"");
      }
    }
    if (v.size() != csv.names.size() + 1) {
      throw core::InputError(path + ":" + std::to_string(row) + ": " + std::to_string(v.size()) + " values, the header has " +
                             std::to_string(csv.names.size() + 1));
    }
    if (!csv.t.empty() && v[0] < csv.t.back()) throw core::InputError(path + ":" + std::to_string(row) + ": time goes back");
    csv.t.push_back(v[0]);
    for (size_t k = 0; k < csv.names.size(); ++k) csv.columns[k].push_back(v[k + 1]);
  }
  if (csv.t.size() < 2) throw core::InputError(path + ": fewer than two rows of results");
  return csv;
}

}  // namespace hydromech::solvers
