#include "solvers/sweep/journal.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"

namespace hydromech::solvers::sweep {

namespace {

namespace fs = std::filesystem;

constexpr const char* kTraceMagic = "hydromech-trace 1";

std::uint64_t Fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string Hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// Tabs, newlines and backslashes escaped: one field of a line.
std::string Escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out;
}

std::string Unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char c = s[++i];
    out += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
  }
  return out;
}

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool ToNumber(const std::string& s, double& v) {
  if (s == "nan") {
    v = std::nan("");
    return true;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

bool ToInt(const std::string& s, long& v) {
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && *end == '\0';
}

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == '\t') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

/// The fields after "run": id, status, limits_met, message, metric count, 4 per metric,
/// stat count, 2 per stat, trace flag.
bool ParseFields(const std::vector<std::string>& f, RunRecord& r) {
  size_t i = 1;
  long id = 0, limits = 0, n = 0, trace = 0;
  if (f.size() < 8 || f[0] != "run" || !ToInt(f[i++], id)) return false;
  r.id = static_cast<int>(id);
  r.status = Unescape(f[i++]);
  if (!ToInt(f[i++], limits)) return false;
  r.limits_met = limits != 0;
  r.message = Unescape(f[i++]);
  if (!ToInt(f[i++], n) || n < 0 || f.size() < i + 4 * static_cast<size_t>(n) + 2) return false;
  r.metrics.assign(static_cast<size_t>(n), {});
  for (MetricValue& m : r.metrics) {
    m.name = Unescape(f[i++]);
    m.unit = Unescape(f[i++]);
    m.status = Unescape(f[i++]);
    if (!ToNumber(f[i++], m.value)) return false;
  }
  if (!ToInt(f[i++], n) || n < 0 || f.size() != i + 2 * static_cast<size_t>(n) + 1) return false;
  r.stats.assign(static_cast<size_t>(n), {});
  for (auto& [name, value] : r.stats) {
    name = Unescape(f[i++]);
    if (!ToNumber(f[i++], value)) return false;
  }
  if (!ToInt(f[i], trace)) return false;
  r.trace = trace != 0;
  return true;
}

void Fsync(std::FILE* f) {
  if (std::fflush(f) != 0 || ::fdatasync(::fileno(f)) != 0) {
    throw std::runtime_error(std::string("cannot write the sweep journal: ") + std::strerror(errno));
  }
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string Fingerprint(const std::vector<std::string>& texts) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string& t : texts) h = Fnv1a(t + '\x1f', h);
  return Hex(h);
}

std::string FormatLine(const RunRecord& r) {
  std::string line = "run";
  const auto add = [&line](const std::string& field) {
    line += '\t';
    line += field;
  };
  add(std::to_string(r.id));
  add(Escape(r.status));
  add(r.limits_met ? "1" : "0");
  add(Escape(r.message));
  add(std::to_string(r.metrics.size()));
  for (const MetricValue& m : r.metrics) {
    add(Escape(m.name));
    add(Escape(m.unit));
    add(Escape(m.status));
    add(Number(m.value));
  }
  add(std::to_string(r.stats.size()));
  for (const auto& [name, value] : r.stats) {
    add(Escape(name));
    add(Number(value));
  }
  add(r.trace ? "1" : "0");
  const std::string sum = Hex(Fnv1a(line));
  add("#" + sum);
  return line + '\n';
}

bool ParseLine(const std::string& line, RunRecord& record) {
  const size_t mark = line.rfind("\t#");
  if (mark == std::string::npos || line.size() != mark + 2 + 16) return false;
  const std::string body = line.substr(0, mark);
  if (Hex(Fnv1a(body)) != line.substr(mark + 2)) return false;
  RunRecord r;
  if (!ParseFields(Fields(body), r)) return false;
  record = std::move(r);
  return true;
}

Journal::Journal(std::string dir, const std::string& fingerprint, bool restart, int part) : dir_(std::move(dir)) {
  std::error_code ec;
  const fs::path stamp = fs::path(dir_) / "fingerprint";
  if (fs::exists(stamp, ec)) {
    const std::string had = ReadText(stamp);
    if (had != fingerprint + "\n" && !restart) {
      throw core::InputError("the spec or its netlists changed since the runs recorded in " + dir_ +
                             ": run with --restart to discard them, or write to another -o");
    }
  }
  if (restart) fs::remove_all(dir_, ec);
  fs::create_directories(fs::path(dir_) / "traces", ec);
  if (ec) throw core::InputError("cannot create the sweep journal " + dir_ + ": " + ec.message());
  if (!fs::exists(stamp, ec)) {
    AtomicFile f(stamp.string());
    std::fprintf(f.get(), "%s\n", fingerprint.c_str());
    f.Commit();
  }
  // One new file per start (rank, process, clock): never a line appended to one cut by a kill.
  const auto now = std::chrono::system_clock::now().time_since_epoch().count();
  const fs::path name = fs::path(dir_) / ("part-" + std::to_string(part) + "-" + std::to_string(::getpid()) + "-" +
                                          std::to_string(now) + ".tsv");
  part_ = std::fopen(name.c_str(), "a");
  if (part_ == nullptr) throw core::InputError("cannot write " + name.string());
}

Journal::~Journal() {
  if (part_ != nullptr) std::fclose(part_);
}

std::map<int, RunRecord> Journal::ReadAll() const {
  std::map<int, RunRecord> out;
  std::vector<fs::path> parts;
  for (const auto& e : fs::directory_iterator(dir_)) {
    if (e.path().extension() == ".tsv") parts.push_back(e.path());
  }
  std::sort(parts.begin(), parts.end());
  for (const fs::path& p : parts) {
    std::ifstream in(p, std::ios::binary);
    std::string line;
    while (std::getline(in, line)) {
      RunRecord r;
      if (ParseLine(line, r)) out.emplace(r.id, std::move(r));
    }
  }
  return out;
}

void Journal::Append(const RunRecord& record) {
  const std::string line = FormatLine(record);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::fwrite(line.data(), 1, line.size(), part_) != line.size()) {
    throw std::runtime_error("cannot write the sweep journal in " + dir_);
  }
  Fsync(part_);
}

void Journal::WriteTrace(int id, const Series& trace) const {
  AtomicFile f((fs::path(dir_) / "traces" / (std::to_string(id) + ".bin")).string());
  std::vector<std::string> fields = {kTraceMagic, std::to_string(trace.t.size()), std::to_string(trace.names.size())};
  for (size_t k = 0; k < trace.names.size(); ++k) {
    fields.push_back(Escape(trace.names[k]));
    fields.push_back(Escape(k < trace.units.size() ? trace.units[k] : ""));
  }
  std::string header;
  for (const std::string& f : fields) header.append(header.empty() ? "" : "\t").append(f);
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), f.get());
  std::fwrite(trace.t.data(), sizeof(double), trace.t.size(), f.get());
  for (const std::vector<double>& c : trace.columns) std::fwrite(c.data(), sizeof(double), c.size(), f.get());
  f.Commit();
}

Series Journal::ReadTrace(int id) const {
  const std::string path = (fs::path(dir_) / "traces" / (std::to_string(id) + ".bin")).string();
  const std::string data = ReadText(path);
  const size_t eol = data.find('\n');
  const std::vector<std::string> f = Fields(data.substr(0, eol == std::string::npos ? 0 : eol));
  long rows = 0, cols = 0;
  if (eol == std::string::npos || f.size() < 3 || f[0] != kTraceMagic || !ToInt(f[1], rows) || !ToInt(f[2], cols) ||
      f.size() != 3 + 2 * static_cast<size_t>(cols) ||
      data.size() != eol + 1 + sizeof(double) * static_cast<size_t>(rows * (cols + 1))) {
    throw std::runtime_error("the trace " + path + " is damaged");
  }
  Series s;
  const char* p = data.data() + eol + 1;
  const auto take = [&](std::vector<double>& v) {
    v.resize(static_cast<size_t>(rows));
    std::memcpy(v.data(), p, sizeof(double) * v.size());
    p += sizeof(double) * v.size();
  };
  take(s.t);
  s.columns.resize(static_cast<size_t>(cols));
  for (long k = 0; k < cols; ++k) {
    s.names.push_back(Unescape(f[3 + 2 * k]));
    s.units.push_back(Unescape(f[4 + 2 * k]));
    take(s.columns[static_cast<size_t>(k)]);
  }
  return s;
}

}  // namespace hydromech::solvers::sweep
