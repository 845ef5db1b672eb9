#pragma once
// The JSON boundary (issue 10, item 5): every read of a netlist document goes through
// these checked accessors. A value of the wrong type, a number that is not finite or
// out of range, nesting that is too deep: each is a core::InputError whose message
// starts with the JSON path of the value ("components.fcv8.params.q_set: expected a
// number or quantity, got an object"), never an nlohmann exception (CLI exit 2, not 1).
// nlohmann-json stays in netlists/: include this header from netlists/*.cpp and tests only.
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "netlists/loader.hpp"

namespace hydromech::netlists {

using Json = nlohmann::ordered_json;

/// Limits of the JSON boundary, named in the messages that enforce them.
inline constexpr int kMaxJsonDepth = 128;          // nested arrays and objects in one document
inline constexpr int kMaxSubcircuitDepth = 16;     // a subcircuit instantiating a subcircuit ...
inline constexpr int kMaxExtendsDepth = 8;         // a netlist extending a netlist ...
inline constexpr double kMaxCount = 1e6;           // "count" of an instance, and of nested counts together
inline constexpr std::size_t kMaxInstances = 1000000;  // component instances after flattening

/// "components" + "fcv8" -> "components.fcv8"; "" + "name" -> "name".
std::string Member(const std::string& path, const std::string& key);
/// "connections" + 2 -> "connections[2]".
std::string Element(const std::string& path, std::size_t index);

/// A value as a message shows it: a scalar as JSON (strings quoted, cut at 60
/// characters), "an object", "an array", "an empty array".
std::string Describe(const Json& v);

/// Throws "<path>: expected <what>, got <Describe(v)>".
[[noreturn]] void FailType(const Json& v, const std::string& path, const std::string& what);

const Json& ExpectObject(const Json& v, const std::string& path, const std::string& what = "an object");
const Json& ExpectArray(const Json& v, const std::string& path, const std::string& what = "an array");
std::string ExpectString(const Json& v, const std::string& path, const std::string& what = "a string");
bool ExpectBool(const Json& v, const std::string& path);

/// obj[key] when obj is an object that has key, else nullptr (never throws).
const Json* Find(const Json& obj, const std::string& key);
/// obj[key], which must exist: "<path>: missing \"key\"".
const Json& Require(const Json& obj, const std::string& key, const std::string& path);
/// obj[key] as a string when present (a type error names <path>.<key>), else fallback.
std::string OptionalString(const Json& obj, const std::string& key, const std::string& path,
                           const std::string& fallback = "");
/// obj[key] as an object when present, else an empty object.
const Json& OptionalObject(const Json& obj, const std::string& key, const std::string& path,
                    const std::string& what = "an object");

/// Throws "<path>.<key>: unknown key (expected one of: ...)" for a key outside allowed.
void CheckKeys(const Json& obj, const std::string& path, const std::set<std::string>& allowed);

/// A list of connections [["a.p", "b.q"], ...]: each a non-empty array of strings.
void CheckConnectionList(const Json& conns, const std::string& path);
/// The list itself an array (its connections unchecked).
const Json& ExpectConnectionList(const Json& conns, const std::string& path);
/// One connection of such a list, at `path`.
void CheckConnection(const Json& conn, const std::string& path);

/// Takes a document's large top-level sections member by member as the parser completes
/// each, instead of the document keeping them: a loader builds from them while the text is
/// parsed, and the document is never whole in memory (ParseJson with a sink).
class SectionSink {
 public:
  virtual ~SectionSink() = default;
  /// The value of the top-level key `key` starts, an object or an array; `before()` gives the
  /// document's members that precede it, complete (a copy, made when asked). True: hand its
  /// members to Take (the document keeps the section, empty).
  virtual bool Open(const std::string& key, bool array, const std::function<Json()>& before) = 0;
  /// A member of the open section: its key (an object's) or index (an array's) and value.
  virtual void Take(const std::string& key, std::size_t index, Json&& value) = 0;
};

/// Parses a document; // and /* */ comments are allowed. Errors:
/// "<source>:<line>:<col>: malformed JSON: ..." for syntax, "<source>: <JSON path>: ..."
/// for a number beyond the range of double or nesting deeper than kMaxJsonDepth.
/// With a sink, the sections it opens go to it and stay empty in the document; a repeated
/// key among a section's members is then the sink's to find.
Json ParseJson(const std::string& text, const std::string& source, SectionSink* sink = nullptr);

/// A file a spec names, relative to the spec's folder `dir`: its absolute, normalised path.
std::string PathIn(const std::string& dir, const std::string& file);

/// A "set" object {"PS": "150 bar", "u.points": [[0, 0]]} as --set overrides (a string as
/// is, else its JSON text); a null or an object is bad input naming its path.
std::vector<Override> OverridesOf(const Json& set, const std::string& path);

/// A quantity as a spec writes it: its SI value and the unit it is written in ("150 bar":
/// 1.5e7, "bar", 1e5); a bare number has no unit (scale 1).
struct Written {
  double si = 0.0;
  std::string unit;
  double scale = 1.0;
  core::Dimension dim;
};
Written WrittenQuantity(const Json& v, const std::string& path);

}  // namespace hydromech::netlists
