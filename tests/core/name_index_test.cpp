// core::NameIndex: instances found by name through their first 8 bytes as a number and the
// whole name where those agree, so names that share a long prefix ("ch1.stand.shoe",
// "ch1.stand.lining"), that are prefixes of one another or that differ only in a byte above
// 0x7f must sort and resolve exactly as std::string compares them. And the instance's JSON
// path, kept only where it is not "components.<name>".
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/component.hpp"
#include "core/network.hpp"

namespace hydromech {
namespace {

class Named final : public core::Component<Named> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "port"};
  static inline const core::Declaration kDeclaration{.type = "test.Named", .doc = "q = p", .ports = {kA}};
  explicit Named(const core::Parameters& p) : Component(p) {}
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(kA) = x.p(kA);
  }
};

std::vector<core::InstanceSpec> InstancesNamed(const std::vector<std::string>& names) {
  std::vector<core::InstanceSpec> out;
  for (const std::string& n : names) {
    out.push_back({std::make_unique<Named>(core::Parameters(n, "components." + n)), 1.0});
  }
  return out;
}

TEST(NameIndex, SortsAndFindsNamesThatShareLongPrefixes) {
  std::vector<std::string> names = {"ch1.stand.shoe", "ch1.stand.lining", "ch1.stand", "ch1.stan", "ch1.sta",
                                    "ch1.stand.shoe2", "ch10.stand", "ch2.stand.shoe", "a", "", "ch1.stand\xc3\xa9",
                                    "ch1.stand.shoe.flange.very.long.name"};
  std::mt19937 rng(7);
  std::shuffle(names.begin(), names.end(), rng);
  const std::vector<core::InstanceSpec> instances = InstancesNamed(names);
  const core::NameIndex index(instances);
  ASSERT_EQ(index.size(), names.size());

  std::vector<std::string> sorted;
  for (int i : index.Sorted()) sorted.push_back(instances[i].component->name());
  std::vector<std::string> expected = names;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(sorted, expected);

  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(index.Find(instances, names[i]), static_cast<int>(i)) << names[i];
  for (const char* missing : {"ch1.stand.sho", "ch1.stand.shoe3", "ch1.st", "ch1.stand.lininG", "b", "ch1.stand\xc3"}) {
    EXPECT_EQ(index.Find(instances, missing), -1) << missing;
  }
}

TEST(NameIndex, TenThousandRandomNamesResolveToThemselves) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> length(0, 20), byte(0, 3);
  std::vector<std::string> names;
  for (int i = 0; i < 10000; ++i) {
    std::string n = "net.sub.";  // a common 8-byte prefix, then a few letters
    const int len = length(rng);
    for (int k = 0; k < len; ++k) n += static_cast<char>("ab.\xff"[byte(rng)]);
    n += std::to_string(i);  // unique
    names.push_back(n);
  }
  const std::vector<core::InstanceSpec> instances = InstancesNamed(names);
  const core::NameIndex index(instances);
  for (size_t i = 0; i < names.size(); ++i) ASSERT_EQ(index.Find(instances, names[i]), static_cast<int>(i));
  EXPECT_EQ(index.Find(instances, "net.sub."), -1);
}

TEST(ComponentPath, KeptOnlyWhereItIsNotComponentsDotName) {
  const Named top(core::Parameters("valve", "components.valve"));
  EXPECT_EQ(top.path(), "components.valve");
  const Named inner(core::Parameters("stand.shoe", "components.stand (brake.CaliperHalf).components.shoe"));
  EXPECT_EQ(inner.path(), "components.stand (brake.CaliperHalf).components.shoe");
}

}  // namespace
}  // namespace hydromech
