// The generic tests every registered component type gets: the AD Jacobian
// equals central finite differences at random admissible points (relative
// 1e-6), and the declared local sparsity (MayDepend) contains every nonzero.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "component_samples.hpp"
#include "components/register.hpp"

namespace hydromech {
namespace {

struct Evaluated {
  std::vector<double> f;
  std::vector<std::vector<double>> dy, dyp;  // [row][col]
};

double Nominal(const core::ComponentBase& c, int k) {
  if (k < c.num_ports()) return core::AcrossNominal(c.declaration().ports[k].domain);
  return c.vars()[k - c.num_ports()].nominal;
}

TEST(GenericComponentTest, EveryTypeHasASample) {
  for (const auto& [type, entry] : DefaultRegistry().entries()) {
    EXPECT_TRUE(testing::ComponentSamples().count(type)) << type << ": add a sample to component_samples.cpp";
  }
}

class JacobianTest : public ::testing::TestWithParam<std::string> {};

TEST_P(JacobianTest, MatchesCentralDifferencesAndDeclaredPattern) {
  const std::string type = GetParam();
  const core::Registry::Entry* entry = DefaultRegistry().Find(type);
  ASSERT_NE(entry, nullptr);
  const auto samples = testing::ComponentSamples().find(type);
  ASSERT_NE(samples, testing::ComponentSamples().end()) << "no sample for " << type;
  std::mt19937 rng(42);
  int sample_index = 0;
  for (const testing::ComponentSample& sample : samples->second) {
    SCOPED_TRACE("sample " + std::to_string(sample_index++));
    core::Parameters params = core::BuildParameters(*entry->declaration, "c", "components.c", sample.values);
    std::unique_ptr<core::ComponentBase> c = entry->create(params);
    for (int p = 0; p < c->num_ports(); ++p) c->SetConnected(p, true);  // exercise optional inputs too
    const int n = c->num_locals();
    std::vector<double> y(n), yp(n), f(n), fp(n), fm(n);
    std::vector<core::Jet> work(2 * n), jf(n);
    for (int trial = 0; trial < 20; ++trial) {
      for (int k = 0; k < n; ++k) {
        auto range = std::pair<double, double>(-2.0, 2.0);
        if (auto it = sample.ranges.find(k); it != sample.ranges.end()) range = it->second;
        std::uniform_real_distribution<double> u(range.first, range.second);
        y[k] = Nominal(*c, k) * u(rng);
        yp[k] = Nominal(*c, k) * u(rng);
      }
      const double t = 0.3 + 0.1 * trial;
      for (int pass = 0; pass < 2; ++pass) {
        std::vector<double>& x = pass == 0 ? y : yp;
        for (int col = 0; col < n; ++col) {
          c->EvalJets(t, false, nullptr, y.data(), yp.data(), pass == 0 ? 1.0 : 0.0, pass == 0 ? 0.0 : 1.0,
                      col - col % core::kDualWidth, work.data(), jf.data());
          const double h = 1e-6 * std::max(std::abs(x[col]), Nominal(*c, col));
          const double x0 = x[col];
          x[col] = x0 + h;
          c->EvalResidual(t, false, nullptr, y.data(), yp.data(), fp.data());
          x[col] = x0 - h;
          c->EvalResidual(t, false, nullptr, y.data(), yp.data(), fm.data());
          x[col] = x0;
          c->EvalResidual(t, false, nullptr, y.data(), yp.data(), f.data());
          for (int r = 0; r < n; ++r) {
            EXPECT_DOUBLE_EQ(jf[r].v, f[r]) << "jet value differs from the double residual, row " << r;
            const double ad = jf[r].d[col % core::kDualWidth];
            const double fd = (fp[r] - fm[r]) / (2.0 * h);
            // Relative 1e-6, with a floor scaled by the size of the row's terms.
            const double floor = 1e-9 * (std::abs(f[r]) + std::abs(fp[r]) + std::abs(fm[r])) / Nominal(*c, col) + 1e-300;
            EXPECT_NEAR(ad, fd, 1e-6 * std::abs(fd) + floor)
                << type << (pass == 0 ? " dF/dy" : " dF/dy'") << " row " << r << " col " << col << " at trial "
                << trial;
            if (ad != 0.0) {
              EXPECT_TRUE(c->MayDepend(r, col)) << type << ": nonzero outside the declared pattern at (" << r << ", "
                                                 << col << ")";
            }
          }
        }
      }
    }
  }
}

std::vector<std::string> AllTypes() {
  std::vector<std::string> types;
  for (const auto& [type, entry] : DefaultRegistry().entries()) types.push_back(type);
  return types;
}

INSTANTIATE_TEST_SUITE_P(AllComponents, JacobianTest, ::testing::ValuesIn(AllTypes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace hydromech
