// The reduced brake system with 25 m of 20 mm pipe between the servo valve and the
// stand (examples/brake_with_line.json): at low frequency the line acts as a pure
// volume (the thesis's claim, section 2.3), so u -> p_brake matches the reduced
// system with the line's volume added to V0, and at DC the reduced system as it is;
// above, the line adds its resonances.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "linear_test_support.hpp"

namespace hydromech {
namespace {

using solvers::Complex;

const std::string kSource = HYDROMECH_SOURCE_DIR;
const netlists::Override kWorkingPoint{"u.points", "[[0, 0.02]]"};  // the example's u before its step

double HydraulicPole(const solvers::DescriptorSystem& sys) {
  // The slowest pole: the valve's conductance against the volume.
  return solvers::Poles(sys).front().f_n;
}

TEST(BrakeWithLine, LowFrequencyMatchesTheReducedSystemAndTheLineResonatesAbove) {
  const auto line = testing::LinearizeFile(kSource + "/examples/brake_with_line.json", {}, {"u.y"}, {"p_brake"});
  const double line_volume = std::numbers::pi / 4 * 0.02 * 0.02 * 25.0;  // 7.854 L
  const auto as_volume = testing::LinearizeFile(kSource + "/netlists/reduced_brake_system.json",
                                                {kWorkingPoint, {"V0", std::to_string(4.44e-3 + line_volume)}},
                                                {"u.y"}, {"p_brake"});
  const auto reduced =
      testing::LinearizeFile(kSource + "/netlists/reduced_brake_system.json", {kWorkingPoint}, {"u.y"}, {"p_brake"});
  const core::Network& net = *line.net.network;
  ASSERT_NEAR(line.sys.y[net.FindProbe("V0.a.p").index], 72.5e5, 1e3);  // spool centred: PS / 2

  // The hydraulic corner: with the line as with its volume (0.035 Hz), not as without it (0.057 Hz).
  const double f_line = HydraulicPole(line.sys), f_volume = HydraulicPole(as_volume.sys);
  std::printf("hydraulic pole: with the line %.5f Hz, line as a volume %.5f Hz, without %.5f Hz\n", f_line, f_volume,
              HydraulicPole(reduced.sys));
  EXPECT_NEAR(f_line / f_volume, 1.0, 5e-3);

  // Below 1 Hz (f_1 / 16) the responses agree within 1 %; at DC all three.
  const std::vector<double> low = solvers::LogFrequencies(1e-3, 1.0, 31);
  const auto g_line = testing::Siso(line.sys, low), g_vol = testing::Siso(as_volume.sys, low);
  for (size_t i = 0; i < low.size(); ++i) {
    EXPECT_LE(std::abs(g_line[i] - g_vol[i]), 0.01 * std::abs(g_vol[i])) << low[i] << " Hz";
  }
  const std::vector<double> dc{1e-5};
  const Complex g0 = testing::Siso(line.sys, dc)[0], g0_reduced = testing::Siso(reduced.sys, dc)[0];
  EXPECT_NEAR(std::abs(g0) / std::abs(g0_reduced), 1.0, 1e-3);

  // Above: resonance peaks at the line's modes (5 .. 200 Hz), none for the volume.
  std::vector<double> f;
  for (int i = 0; i <= 3900; ++i) f.push_back(5.0 + 0.05 * i);
  const auto peaks = [&](const solvers::DescriptorSystem& sys) {
    const auto g = testing::Siso(sys, f);
    std::vector<double> out;
    for (size_t i = 1; i + 1 < g.size(); ++i) {
      if (std::abs(g[i]) > std::abs(g[i - 1]) && std::abs(g[i]) >= std::abs(g[i + 1])) out.push_back(f[i]);
    }
    return out;
  };
  const auto line_peaks = peaks(line.sys);
  EXPECT_TRUE(peaks(as_volume.sys).empty());
  ASSERT_GE(line_peaks.size(), 6u);
  std::vector<double> modes;
  for (const auto& p : solvers::Poles(line.sys)) {
    if (p.p.imag() > 0.0 && p.zeta < 0.2 && p.f_n > 5.0 && p.f_n < 200.0) modes.push_back(p.p.imag() / (2 * std::numbers::pi));
  }
  std::printf("peaks of |p_brake/u| with the line [Hz]:");
  for (double p : line_peaks) {
    std::printf(" %.2f", p);
    double nearest = INFINITY;
    for (double m : modes) nearest = std::min(nearest, std::abs(m - p) / m);
    EXPECT_LT(nearest, 0.03) << "peak at " << p << " Hz is not at a line mode";
  }
  std::printf("\n");
  EXPECT_NEAR(line_peaks.front(), 16.2, 0.5);  // the first line mode, between c/(4L) and c/(2L)
}

}  // namespace
}  // namespace hydromech
