// The core's side of the component API: what a declaration says is checked by the
// core (bounds with open and closed ends, whole numbers, allowed texts, alternatives),
// a misplaced handle is a developer error at registration, and a Jacobian pattern
// declared too narrow is caught when the network is built instead of dropping entries.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "core/component.hpp"
#include "core/network.hpp"
#include "core/registry.hpp"

namespace hydromech {
namespace {

/// Two hydraulic ports joined by a linear conductance: q = G (p_a - p_b).
/// `narrow` declares (wrongly) that the flow at a does not depend on p_b.
class Conductance final : public core::Component<Conductance> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet"};
  static constexpr core::SignalIn kG = core::SignalIn{2, "g", "conductance input"}.Optional();
  static inline const core::RealParam kGParam = core::Real("G", "m^3/(s Pa)", "conductance").Positive().Optional();
  static inline const core::RealParam kFrac = core::Real("frac", "1", "a fraction").Default(0.5).Above(0.0).AtMost(1.0);
  static inline const core::IntParam kN = core::Integer("N", "a count").Default(1).AtLeast(1).AtMost(100);
  static inline const core::TextParam kLaw = core::Text("law", "flow law").Default("linear").OneOf({"linear", "none"});
  static inline const core::RealParam kL = core::Real("L", "m", "pipe length").Positive().Optional();
  static inline const core::RealParam kD = core::Real("d", "m", "pipe diameter").Positive().Optional();
  static inline const core::Declaration kDeclaration{
      .type = "test.Conductance",
      .doc = "q = G (p_a - p_b)",
      .ports = {kA, kB, kG},
      .params = {kGParam, kFrac, kN, kLaw, kL, kD},
      .alternatives = {core::OneOf({{"G"}, {"L", "d"}, {"g"}})}};

  Conductance(const core::Parameters& p, bool narrow = false)
      : Component(p), G_(p.GetOr(kGParam, 1e-9)), narrow_(narrow) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T g = Connected(kG) ? x.in(kG) : T(G_);
    const T q = g * (x.p(kA) - x.p(kB));
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  void DeclarePattern(core::Pattern& p) const override {
    if (narrow_) p.Only(kA, {kA, kG});  // wrong: q_a depends on p_b too
  }

 private:
  double G_;
  bool narrow_;
};

/// Holds its port at a pressure: the other end of the conductance.
class Source final : public core::Component<Source> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "port"};
  static constexpr core::Var kQ{0, "q", "m^3/s", "flow", 1e-4};
  static inline const core::Declaration kDeclaration{
      .type = "test.Source", .doc = "p = 1 bar", .ports = {kA}, .params = {}, .vars = {kQ}};
  explicit Source(const core::Parameters& p) : Component(p) {}
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(kA) = -x.var(kQ);
    eq.internal(kQ) = (x.p(kA) - 1e5) / 1e5;
  }
};

/// A Source that judges its termination (as a transmission line's end does).
class JudgingSource final : public core::Component<JudgingSource> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "test.JudgingSource", .doc = "p = 1 bar", .ports = {Source::kA}, .params = {}, .vars = {Source::kQ}};
  explicit JudgingSource(const core::Parameters& p) : Component(p) {}
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(Source::kA) = -x.var(Source::kQ);
    eq.internal(Source::kQ) = (x.p(Source::kA) - 1e5) / 1e5;
  }
  void CheckTermination(int, const core::Termination& t, std::string& error, std::string&) const override {
    if (t.blocked) error = "blocked";
  }
};

core::Parameters ParamsOf(const core::Declaration& d, const core::GivenValues& v, const std::string& name = "c") {
  return core::BuildParameters(d, name, "components." + name, v);
}

core::GivenValues Given(std::map<std::string, double> reals, std::map<std::string, std::string> texts = {}) {
  return {std::move(reals), std::move(texts), {}};
}

std::string ErrorOf(const core::GivenValues& v) {
  try {
    Conductance c(ParamsOf(Conductance::kDeclaration, v));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Declaration, BoundsWithOpenAndClosedEnds) {
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}, {"frac", 1.0}})), "no error");  // closed upper end
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}, {"frac", 0.0}})), "components.c.params.frac: must lie in (0, 1], got 0");
  EXPECT_EQ(ErrorOf(Given({{"G", -1.0}})), "components.c.params.G: must be positive, got -1 m^3/(s Pa)");
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}, {"N", 2.5}})), "components.c.params.N: expected a whole number, got 2.5");
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}, {"N", 1e10}})), "components.c.params.N: must lie in [1, 100], got 1e+10");
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}}, {{"law", "cubic"}})),
            "components.c.params.law: expected one of \"linear\", \"none\", got \"cubic\"");
}

TEST(Declaration, AlternativesAreCheckedByTheCore) {
  EXPECT_EQ(ErrorOf(Given({{"L", 2.0}, {"d", 0.01}})), "no error");
  EXPECT_EQ(ErrorOf(Given({{"G", 1e-9}, {"L", 2.0}, {"d", 0.01}})),
            "components.c.params.G: give G, or L and d, or connect the input 'g', not both G and L and d");
  EXPECT_EQ(ErrorOf(Given({{"L", 2.0}})),
            "components.c.params.d: needed together with L and d (give G, or L and d, or connect the input 'g')");
  // None given: only known once the connections are (the input g may give it).
  Conductance open(ParamsOf(Conductance::kDeclaration, {}));
  try {
    open.CheckAlternatives();
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "components.c.params.G: give G, or L and d, or connect the input 'g'");
  }
  open.SetConnected(Conductance::kG.index, true);
  EXPECT_NO_THROW(open.CheckAlternatives());
  Conductance both(ParamsOf(Conductance::kDeclaration, Given({{"G", 1e-9}})));
  both.SetConnected(Conductance::kG.index, true);
  EXPECT_THROW(both.CheckAlternatives(), core::InputError);
}

TEST(Declaration, AMisplacedHandleIsRejectedAtRegistration) {
  core::Declaration d = Conductance::kDeclaration;
  std::swap(d.ports[0], d.ports[1]);
  EXPECT_THROW(core::CheckDeclaration(d), core::InternalError);
  core::Declaration alt = Conductance::kDeclaration;
  alt.alternatives = {core::OneOf({{"G"}, {"frac"}})};  // frac is not optional
  EXPECT_THROW(core::CheckDeclaration(alt), core::InternalError);
  EXPECT_NO_THROW(core::CheckDeclaration(Conductance::kDeclaration));
}

std::unique_ptr<core::Network> Build(bool narrow) {
  std::vector<core::InstanceSpec> inst;
  inst.push_back({std::make_unique<Source>(ParamsOf(Source::kDeclaration, {}, "s1")), 1.0});
  inst.push_back({std::make_unique<Source>(ParamsOf(Source::kDeclaration, {}, "s2")), 1.0});
  inst.push_back({std::make_unique<Conductance>(ParamsOf(Conductance::kDeclaration, Given({{"G", 1e-9}}), "c"),
                                                narrow),
                  1.0});
  std::vector<core::ConnectionSpec> conn = {{{{0, 0}, {2, 0}}, "connections[0]"}, {{{1, 0}, {2, 1}}, "connections[1]"}};
  return std::make_unique<core::Network>(std::move(inst), conn);
}

TEST(Declaration, APatternTooNarrowIsCaughtWhenTheNetworkIsBuilt) {
  EXPECT_NO_THROW(Build(false));
  try {
    Build(true);
    FAIL() << "a pattern that drops dq_a/dp_b was accepted";
  } catch (const core::InternalError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.Conductance (components.c): equation slot port a depends on port b outside its declared "
              "pattern (DeclarePattern)");
  }
}

// The network works out terminations only for components with their own CheckTermination:
// a judging component on a blocked port is rejected, a plain one is not asked.
TEST(Declaration, OnlyComponentsWithTheirOwnCheckTerminationAreJudged) {
  const Source plain(ParamsOf(Source::kDeclaration, {}, "s"));
  const JudgingSource judging(ParamsOf(JudgingSource::kDeclaration, {}, "j"));
  EXPECT_FALSE(plain.JudgesTerminations());
  EXPECT_TRUE(judging.JudgesTerminations());
  std::vector<core::InstanceSpec> inst;
  inst.push_back({std::make_unique<JudgingSource>(ParamsOf(JudgingSource::kDeclaration, {}, "j")), 1.0});
  try {
    core::Network net(std::move(inst), {});
    FAIL() << "a judging component's blocked port was not judged";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.j: blocked"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydromech
