#include "netlists/json_access.hpp"

#include <vector>

#include "core/errors.hpp"
#include "core/suggest.hpp"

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

void CheckConnectionList(const Json& conns, const std::string& path) {
  ExpectArray(conns, path, "an array of lists of \"instance.port\"");
  for (std::size_t i = 0; i < conns.size(); ++i) {
    const std::string ip = Element(path, i);
    if (!conns[i].is_array() || conns[i].empty()) FailType(conns[i], ip, "a list of \"instance.port\" strings");
    for (std::size_t k = 0; k < conns[i].size(); ++k) ExpectString(conns[i][k], Element(ip, k), "\"instance.port\"");
  }
}

namespace {

/// Where the parser is: the open arrays and objects, their current key or element index.
class PathTracker {
 public:
  explicit PathTracker(const std::string& source) : source_(source) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
          throw InputError(source_ + ": " + Path() + ": arrays and objects nested deeper than " +
                           std::to_string(kMaxJsonDepth) + " levels");
        }
        frames_.push_back({event == Json::parse_event_t::array_start, "", 0});
        break;
      case Json::parse_event_t::key: frames_.back().key = parsed.get<std::string>(); break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        frames_.pop_back();
        Next();
        break;
      case Json::parse_event_t::value: Next(); break;
    }
    return true;
  }

  /// The JSON path of the value being parsed ("" at the top).
  std::string Path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.array ? Element(p, f.count) : Member(p, f.key);
    return p.empty() ? "(top level)" : p;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    std::size_t count;
  };
  void Next() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
  }
  const std::string& source_;
  std::vector<Frame> frames_;
};

std::string WithoutPrefix(const std::string& what) {
  // "[json.exception.out_of_range.406] number overflow parsing '1e999'" -> "number overflow ..."
  const std::size_t p = what.find("] ");
  return p == std::string::npos ? what : what.substr(p + 2);
}

}  // namespace

Json ParseJson(const std::string& text, const std::string& source) {
  PathTracker tracker(source);
  try {
    return Json::parse(
        text, [&](int d, Json::parse_event_t e, Json& j) { return tracker(d, e, j); }, true,
        /*ignore_comments=*/true);
  } catch (const Json::parse_error& e) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    if (const std::size_t p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": malformed JSON: " + what);
  } catch (const Json::out_of_range& e) {
    // A number beyond the range of double (1e999): nlohmann reports no position.
    throw InputError(source + ": " + tracker.Path() + ": " + WithoutPrefix(e.what()) +
                     " (a number must be finite, at most about 1.8e308)");
  } catch (const Json::exception& e) {
    throw InputError(source + ": malformed JSON: " + WithoutPrefix(e.what()));
  }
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

}  // namespace hydromech::netlists
