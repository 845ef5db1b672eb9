#include "netlists/json_access.hpp"

#include <cmath>
#include <filesystem>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "core/units.hpp"

namespace hydromech::netlists {

using core::InputError;

std::string Member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Element(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string Describe(const Json& v) {
  if (v.is_object()) return v.empty() ? "an empty object" : "an object";
  if (v.is_array()) return v.empty() ? "an empty array" : "an array";
  // replace: a string from --set need not be valid UTF-8, and dump() would throw.
  const std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

void FailType(const Json& v, const std::string& path, const std::string& what) {
  throw InputError(path + ": expected " + what + ", got " + Describe(v));
}

const Json& ExpectObject(const Json& v, const std::string& path, const std::string& what) {
  if (!v.is_object()) FailType(v, path, what);
  return v;
}

const Json& ExpectArray(const Json& v, const std::string& path, const std::string& what) {
  if (!v.is_array()) FailType(v, path, what);
  return v;
}

std::string ExpectString(const Json& v, const std::string& path, const std::string& what) {
  if (!v.is_string()) FailType(v, path, what);
  return v.get<std::string>();
}

bool ExpectBool(const Json& v, const std::string& path) {
  if (!v.is_boolean()) FailType(v, path, "true or false");
  return v.get<bool>();
}

const Json* Find(const Json& obj, const std::string& key) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const Json& Require(const Json& obj, const std::string& key, const std::string& path) {
  const Json* v = Find(obj, key);
  if (v == nullptr) throw InputError((path.empty() ? "" : path + ": ") + "missing \"" + key + "\"");
  return *v;
}

std::string OptionalString(const Json& obj, const std::string& key, const std::string& path,
                           const std::string& fallback) {
  const Json* v = Find(obj, key);
  return v == nullptr ? fallback : ExpectString(*v, Member(path, key));
}

const Json& OptionalObject(const Json& obj, const std::string& key, const std::string& path,
                           const std::string& what) {
  static const Json kEmpty = Json::object();
  const Json* v = Find(obj, key);
  return v == nullptr ? kEmpty : ExpectObject(*v, Member(path, key), what);
}

void CheckConnection(const Json& conn, const std::string& path) {
  if (!conn.is_array() || conn.empty()) FailType(conn, path, "a list of \"instance.port\" strings");
  for (std::size_t k = 0; k < conn.size(); ++k) ExpectString(conn[k], Element(path, k), "\"instance.port\"");
}

const Json& ExpectConnectionList(const Json& conns, const std::string& path) {
  return ExpectArray(conns, path, "an array of lists of \"instance.port\"");
}

void CheckConnectionList(const Json& conns, const std::string& path) {
  ExpectConnectionList(conns, path);
  for (std::size_t i = 0; i < conns.size(); ++i) CheckConnection(conns[i], Element(path, i));
}

namespace {

/// Builds the document from the parser's events (nlohmann's SAX interface) in linear time:
/// a member is appended to its object (ordered_map's own insertion looks for the key first,
/// which made an object of n members cost n^2: 70 % of loading a 50 000-node netlist), a
/// repeated key is bad input, and the path of the value being parsed is known for errors.
class DomBuilder {
 public:
  DomBuilder(const std::string& source, SectionSink* sink) : source_(source), sink_(sink) {}
  Json& root() { return root_; }

  bool null() { return Put(Json(nullptr)); }
  bool boolean(bool v) { return Put(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return Put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return Put(Json(v)); }
  bool number_float(Json::number_float_t v, const std::string& text) {
    if (!std::isfinite(v)) {
      throw InputError(source_ + ": " + Path() + ": number overflow parsing '" + text +
                       "' (a number must be finite, at most about 1.8e308)");
    }
    return Put(Json(v));
  }
  bool string(std::string& v) { return Put(Json(std::move(v))); }
  bool binary(Json::binary_t&) { throw InputError(source_ + ": " + Path() + ": binary values are not JSON"); }
  bool start_object(std::size_t) { return Open(Json(Json::value_t::object), false); }
  bool start_array(std::size_t) { return Open(Json(Json::value_t::array), true); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }
  bool key(std::string& k) {
    Frame& f = Top();
    const bool repeated = Repeated(f, k);
    f.key = std::move(k);
    if (repeated) throw InputError(source_ + ": " + Path() + ": the key appears twice in its object");
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    std::string what = e.what();
    if (e.id == 406) {  // "[json.exception.out_of_range.406] number overflow parsing '1e999'": the path is known
      throw InputError(source_ + ": " + Path() + ": " + what.substr(what.find("] ") + 2) +
                       " (a number must be finite, at most about 1.8e308)");
    }
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < position && i < text_->size(); ++i) {
      if ((*text_)[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    if (const std::size_t p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(source_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": malformed JSON: " + what);
  }
  void set_text(const std::string& text) { text_ = &text; }

  /// The JSON path of the value being parsed ("(top level)" at the top).
  std::string Path() const {
    std::string p;
    for (std::size_t d = 0; d < depth_; ++d) {
      const Frame& f = frames_[d];
      p = f.array ? Element(p, f.count) : Member(p, f.key);
    }
    return p.empty() ? "(top level)" : p;
  }

 private:
  // An object's members are collected in `members` and moved into the object when it
  // closes: ordered_map is a vector of pair<const key, value>, whose growth copies every
  // member (the whole subtree) instead of moving it, since the const key cannot move.
  struct Frame {
    Json* value = nullptr;
    bool array = false;
    bool streamed = false;  // a section whose members go to the sink
    std::string key;
    std::size_t count = 0;
    std::vector<std::pair<std::string, Json>> members;
  };
  static constexpr std::size_t kKeptCapacity = 64;  // members' buffers up to this size are reused
  static constexpr std::size_t kScan = 16;  // objects up to this size: a repeated key is found by a scan
  /// Whether the open object has the key already (a small object; a large one is checked when it closes).
  static bool Repeated(const Frame& f, const std::string& k) {
    if (f.members.size() >= kScan) return false;
    for (const auto& m : f.members) {
      if (m.first == k) return true;
    }
    return false;
  }
  /// A large object's repeated key, once all members are in (their keys no longer move).
  const std::string* RepeatedInLarge(const Frame& f) const {
    if (f.members.size() <= kScan) return nullptr;
    std::unordered_set<std::string_view> seen;
    seen.reserve(f.members.size());
    for (const auto& m : f.members) {
      if (!seen.insert(m.first).second) return &m.first;
    }
    return nullptr;
  }
  /// Appends v to the open array or object (or makes it the document); returns where it went.
  Json* Place(Json&& v) {
    if (depth_ == 0) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = Top();
    if (f.array) {
      auto& a = f.value->get_ref<Json::array_t&>();
      a.push_back(std::move(v));
      return &a.back();
    }
    f.members.emplace_back(f.key, std::move(v));  // f.key stays for Path(); no search (keys are checked in key())
    return &f.members.back().second;
  }
  /// A scalar: placed (or given to the sink), and the array's index moves on.
  bool Put(Json&& v) {
    if (depth_ > 0 && Top().streamed) {
      sink_->Take(Top().key, Top().count, std::move(v));
    } else {
      Place(std::move(v));
    }
    if (depth_ > 0 && Top().array) ++Top().count;
    return true;
  }
  /// The document's members before the top-level value now opening (the last member).
  Json Before() const {
    const auto& m = frames_[0].members;
    Json before(Json::value_t::object);
    auto& o = before.get_ref<Json::object_t&>();
    o.reserve(m.size());
    for (std::size_t k = 0; k + 1 < m.size(); ++k) o.emplace_back(m[k].first, m[k].second);
    return before;
  }
  bool Open(Json&& v, bool array) {
    if (depth_ >= static_cast<std::size_t>(kMaxJsonDepth)) {
      throw InputError(source_ + ": " + Path() + ": arrays and objects nested deeper than " +
                       std::to_string(kMaxJsonDepth) + " levels");
    }
    Json* placed = Place(std::move(v));  // the parent's index moves on when it closes
    const bool streamed = depth_ == 1 && sink_ != nullptr && !Top().array && sink_->Open(Top().key, array, [this] { return Before(); });
    if (depth_ == frames_.size()) frames_.emplace_back();
    Frame& f = frames_[depth_++];  // a frame of this depth keeps its members' capacity
    f.value = placed;
    f.array = array;
    f.streamed = streamed;
    f.key.clear();
    f.count = 0;
    return true;
  }
  bool Close() {
    Frame& f = Top();
    if (const std::string* k = f.array ? nullptr : RepeatedInLarge(f)) {
      f.key = *k;  // for Path()
      throw InputError(source_ + ": " + Path() + ": the key appears twice in its object");
    }
    if (!f.array) {
      auto& o = f.value->get_ref<Json::object_t&>();
      o.reserve(f.members.size());
      for (auto& [k, v] : f.members) o.emplace_back(std::move(k), std::move(v));
      f.members.clear();
      if (f.members.capacity() > kKeptCapacity) f.members = {};  // a large object's buffer goes now
    }
    --depth_;
    if (depth_ > 0 && Top().streamed) Hand(Top());
    if (depth_ > 0 && Top().array) ++Top().count;
    return true;
  }
  /// The member of a streamed section that just closed, out of the document into the sink.
  void Hand(Frame& section) {
    Json v;
    if (section.array) {
      auto& a = section.value->get_ref<Json::array_t&>();
      v = std::move(a.back());
      a.pop_back();
    } else {
      v = std::move(section.members.back().second);
      section.members.pop_back();
    }
    sink_->Take(section.key, section.count, std::move(v));
  }
  Frame& Top() { return frames_[depth_ - 1]; }
  const std::string& source_;
  SectionSink* sink_ = nullptr;
  const std::string* text_ = nullptr;
  Json root_;
  std::vector<Frame> frames_;  // frames_[0, depth_) are open; deeper ones wait to be reused
  std::size_t depth_ = 0;
};

std::string WithoutPrefix(const std::string& what) {
  // "[json.exception.out_of_range.406] number overflow parsing '1e999'" -> "number overflow ..."
  const std::size_t p = what.find("] ");
  return p == std::string::npos ? what : what.substr(p + 2);
}

}  // namespace

Json ParseJson(const std::string& text, const std::string& source, SectionSink* sink) {
  DomBuilder builder(source, sink);
  builder.set_text(text);
  try {
    Json::sax_parse(text, &builder, nlohmann::detail::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
  } catch (const Json::exception& e) {
    throw InputError(source + ": malformed JSON: " + WithoutPrefix(e.what()));
  }
  return std::move(builder.root());
}

void CheckKeys(const Json& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : obj.items()) {
    if (allowed.count(key)) continue;
    std::string names;
    for (const std::string& a : allowed) names += " " + a;
    throw InputError(Member(path, key) + ": unknown key" +
                     core::DidYouMean(key, std::vector<std::string>(allowed.begin(), allowed.end())) +
                     " (expected one of:" + names + ")");
  }
}

/// {"PS": "150 bar", "u.points": [[0, 0]]} -> --set overrides (a string as is, else its JSON).
std::vector<Override> OverridesOf(const Json& set, const std::string& path) {
  std::vector<Override> out;
  ExpectObject(set, path, "an object {NAME: VALUE}");
  for (const auto& [name, value] : set.items()) {
    if (value.is_null() || value.is_object()) FailType(value, Member(path, name), "a number, quantity, string or array");
    out.push_back({name, value.is_string() ? value.get<std::string>() : value.dump()});
  }
  return out;
}

/// A quantity in the spec: its SI value and the unit it is written in ("150 bar" -> "bar").
Written WrittenQuantity(const Json& v, const std::string& path) {
  if (v.is_number()) return Written{v.get<double>(), "", 1.0, {}};
  if (!v.is_string()) FailType(v, path, "a number or a quantity (\"150 bar\")");
  const std::string text = v.get<std::string>();
  try {
    const core::Quantity q = core::ParseQuantity(text);
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    std::string unit(end);
    unit.erase(0, unit.find_first_not_of(" \t"));
    const double scale = unit.empty() ? 1.0 : core::ParseUnit(unit).scale;
    return Written{q.si, unit, scale, q.dim};
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

std::string PathIn(const std::string& dir, const std::string& file) {
  return std::filesystem::absolute(std::filesystem::path(dir) / file).lexically_normal().string();
}

}  // namespace hydromech::netlists
