// The JSON boundary under mutation (issue 10, item 5): every netlist of the repository
// (netlists/**/*.json, examples/*.json, examples/design/*.json; examples/sweeps/ holds sweep
// specs, tests/solvers/sweep_test.cpp checks those) with one value at a time replaced by a
// value of another JSON type, loaded in-process as `hydromech run` loads it (LoadNetlistFile reads
// the file and calls LoadNetlistText, which parses, resolves "extends" and subcircuits and
// builds the core::Network; nothing is integrated). The only exception allowed is
// core::InputError; any other type (an nlohmann type_error, std::out_of_range, ...) or a
// crash is a finding.
//
// Every value (each leaf and each object/array member, not the document itself) of every
// file becomes each of the 9 substitutions in turn: 26 files, about 15700 loads, about 21 s
// on one core in a Release build. A subcircuit file (netlists/library) is mutated inside the
// first netlist that uses it: its definition replaces the file name in that netlist's
// "subcircuits". The plant's and the design's files (netlists/plant/, examples/design/) are
// sampled: 40 values each, seeded by the file's name; under the sanitizers every file is
// sampled (15 values, a large file 5), the Release run covers every value of the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <typeinfo>

#include "core/errors.hpp"
#include "netlists/json_access.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

namespace fs = std::filesystem;
using netlists::Json;

const std::vector<std::pair<const char*, Json>>& Substitutions() {
  static const std::vector<std::pair<const char*, Json>> kSubstitutions{
      {"null", Json()},       {"bool", Json(true)},       {"integer", Json(42)},
      {"float", Json(0.5)},   {"huge", Json(1e300)},      {"negative", Json(-1)},
      {"string", Json("x")},  {"empty array", Json::array()}, {"empty object", Json::object()}};
  return kSubstitutions;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> NetlistFiles() {
  const fs::path root = HYDROMECH_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root / "netlists")) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  for (const fs::path dir : {root / "examples", root / "examples" / "design"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every value below the document, as JSON pointers, in document order.
void CollectPointers(const Json& v, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
  if (v.is_object()) {
    for (const auto& [key, member] : v.items()) {
      out.push_back(at / key);
      CollectPointers(member, at / key, out);
    }
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) {
      out.push_back(at / i);
      CollectPointers(v[i], at / i, out);
    }
  }
}

/// Where a file is loaded: itself, or (a subcircuit file) the first netlist naming it in "subcircuits".
struct Host {
  fs::path file;
  Json document;
  std::string subcircuit;  // the key in document["subcircuits"] that the mutated file replaces; "" for itself
};

Host HostOf(const fs::path& file, const std::vector<fs::path>& files) {
  std::error_code ec;
  for (const fs::path& other : files) {
    const Json doc = netlists::ParseJson(ReadText(other), other.string());
    const Json* subs = netlists::Find(doc, "subcircuits");
    if (subs == nullptr || !subs->is_object()) continue;
    for (const auto& [name, def] : subs->items()) {
      if (def.is_string() && fs::equivalent(other.parent_path() / def.get<std::string>(), file, ec)) {
        return Host{other, doc, name};
      }
    }
  }
  return Host{file, Json(), ""};
}

struct Outcome {
  size_t loads = 0, accepted = 0, input_errors = 0;
  std::vector<std::string> findings;
  std::string last_error;
};

/// One load through the CLI's path; anything but success or core::InputError is a finding.
/// Returns whether the netlist loaded.
bool LoadOne(const Host& host, const Json& mutated, const std::string& what, Outcome& out) {
  Json doc = mutated;
  if (!host.subcircuit.empty()) {
    doc = host.document;
    doc["subcircuits"][host.subcircuit] = mutated;
  }
  const std::string text = doc.dump(1);
  const std::string dir = host.file.parent_path().string();
  ++out.loads;
  try {
    netlists::LoadNetlistText(text, host.file.string(), {}, DefaultRegistry(), dir);
    ++out.accepted;
    return true;
  } catch (const core::InputError& e) {
    ++out.input_errors;
    out.last_error = e.what();
  } catch (const std::exception& e) {
    out.findings.push_back(what + ": " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    out.findings.push_back(what + ": a non-std exception");
  }
  return false;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// The large networks (netlists/plant/: the whole plant, 300 unknowns, its subcircuit files
/// mutated inside it; examples/design/: the brake channel with 20 pipe segments) get a seeded
/// sample of kLargeSample values per file instead of all of them: every value would be 6000
/// plant loads, minutes under the sanitizers. Under the sanitizers (about 13x slower: 270 s on
/// two cores for every value of every file) each file gets a sample of kSanitizedSample
/// values, a large one kSanitizedLargeSample; the Release run of the same test mutates every
/// value of the others.
constexpr size_t kLargeSample = 40;
constexpr size_t kSanitizedSample = 15, kSanitizedLargeSample = 5;
void SampleValues(const fs::path& file, std::vector<Json::json_pointer>& pointers) {
  const std::string folder = file.parent_path().filename().string();
  const bool large = folder == "plant" || folder == "design";
  const size_t keep = kSanitized ? (large ? kSanitizedLargeSample : kSanitizedSample)
                                 : (large ? kLargeSample : pointers.size());
  if (pointers.size() <= keep) return;
  std::mt19937 rng(static_cast<unsigned>(std::hash<std::string>{}(file.filename().string())));
  std::shuffle(pointers.begin(), pointers.end(), rng);
  pointers.resize(keep);
}

TEST(JsonMutation, EveryValueOfEveryNetlistAsAnotherTypeIsAnInputErrorOrLoads) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<fs::path> files = NetlistFiles();
  ASSERT_GE(files.size(), 10u);
  const auto& subs = Substitutions();
  Outcome out;
  for (const fs::path& file : files) {
    const Json original = netlists::ParseJson(ReadText(file), file.string());
    const Host host = HostOf(file, files);
    EXPECT_TRUE(LoadOne(host, original, file.string() + " (unchanged)", out)) << file << ": " << out.last_error;
    std::vector<Json::json_pointer> pointers;
    CollectPointers(original, Json::json_pointer(), pointers);
    SampleValues(file, pointers);
    for (const Json::json_pointer& ptr : pointers) {
      for (const auto& [name, value] : subs) {
        Json mutated = original;
        mutated[ptr] = value;
        LoadOne(host, mutated, file.string() + " " + ptr.to_string() + " = " + name, out);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu files, %zu loads in %.1f s: %zu loaded, %zu core::InputError, %zu findings\n", files.size(),
              out.loads, seconds, out.accepted, out.input_errors, out.findings.size());
  for (size_t i = 0; i < out.findings.size() && i < 30; ++i) ADD_FAILURE() << out.findings[i];
  EXPECT_TRUE(out.findings.empty()) << out.findings.size() << " loads threw something other than core::InputError";
  EXPECT_GT(out.input_errors, out.loads / 4);  // the mutations do reach the checks
}

}  // namespace
}  // namespace hydromech
