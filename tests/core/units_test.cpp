#include "core/units.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace hydromech::core {
namespace {

constexpr double kPi = std::numbers::pi;

constexpr Dimension Dim(int kg, int m, int s, int a = 0, int k = 0, int rad = 0) {
  return Dimension{{kg, m, s, a, k, rad}};
}

// The InputError message of fn(), or "" when it does not throw one.
template <typename Fn>
std::string InputErrorMessage(Fn fn) {
  try {
    fn();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

struct UnitCase {
  const char* text;
  double scale;
  Dimension dim;
};

class ParseUnitTest : public ::testing::TestWithParam<UnitCase> {};

TEST_P(ParseUnitTest, ScaleAndDimension) {
  const UnitCase& c = GetParam();
  const Unit unit = ParseUnit(c.text);
  EXPECT_DOUBLE_EQ(unit.scale, c.scale) << c.text;
  EXPECT_EQ(unit.dim, c.dim) << c.text << " -> " << DescribeDimension(unit.dim);
}

INSTANTIATE_TEST_SUITE_P(
    AllSymbols, ParseUnitTest,
    ::testing::Values(UnitCase{"1", 1.0, Dim(0, 0, 0)}, UnitCase{"%", 0.01, Dim(0, 0, 0)},
                      UnitCase{"kg", 1.0, Dim(1, 0, 0)}, UnitCase{"g", 1e-3, Dim(1, 0, 0)},
                      UnitCase{"mg", 1e-6, Dim(1, 0, 0)}, UnitCase{"t", 1e3, Dim(1, 0, 0)},
                      UnitCase{"m", 1.0, Dim(0, 1, 0)},
                      UnitCase{"mm", 1e-3, Dim(0, 1, 0)}, UnitCase{"um", 1e-6, Dim(0, 1, 0)},
                      UnitCase{"\u00B5m", 1e-6, Dim(0, 1, 0)}, UnitCase{"nm", 1e-9, Dim(0, 1, 0)},
                      UnitCase{"pm", 1e-12, Dim(0, 1, 0)}, UnitCase{"dm", 0.1, Dim(0, 1, 0)},
                      UnitCase{"dam", 10.0, Dim(0, 1, 0)}, UnitCase{"km", 1e3, Dim(0, 1, 0)},
                      UnitCase{"s", 1.0, Dim(0, 0, 1)}, UnitCase{"ms", 1e-3, Dim(0, 0, 1)},
                      UnitCase{"min", 60.0, Dim(0, 0, 1)}, UnitCase{"h", 3600.0, Dim(0, 0, 1)},
                      UnitCase{"A", 1.0, Dim(0, 0, 0, 1)}, UnitCase{"mA", 1e-3, Dim(0, 0, 0, 1)},
                      UnitCase{"K", 1.0, Dim(0, 0, 0, 0, 1)}, UnitCase{"N", 1.0, Dim(1, 1, -2)},
                      UnitCase{"kN", 1e3, Dim(1, 1, -2)}, UnitCase{"daN", 10.0, Dim(1, 1, -2)},
                      UnitCase{"Pa", 1.0, Dim(1, -1, -2)}, UnitCase{"kPa", 1e3, Dim(1, -1, -2)},
                      UnitCase{"MPa", 1e6, Dim(1, -1, -2)}, UnitCase{"GPa", 1e9, Dim(1, -1, -2)},
                      UnitCase{"bar", 1e5, Dim(1, -1, -2)}, UnitCase{"mbar", 100.0, Dim(1, -1, -2)},
                      UnitCase{"psi", 6894.757293168361, Dim(1, -1, -2)},
                      UnitCase{"L", 1e-3, Dim(0, 3, 0)}, UnitCase{"l", 1e-3, Dim(0, 3, 0)},
                      UnitCase{"mL", 1e-6, Dim(0, 3, 0)}, UnitCase{"ml", 1e-6, Dim(0, 3, 0)},
                      UnitCase{"cL", 1e-5, Dim(0, 3, 0)}, UnitCase{"cc", 1e-6, Dim(0, 3, 0)},
                      UnitCase{"St", 1e-4, Dim(0, 2, -1)}, UnitCase{"cSt", 1e-6, Dim(0, 2, -1)},
                      UnitCase{"P", 0.1, Dim(1, -1, -1)}, UnitCase{"cP", 1e-3, Dim(1, -1, -1)},
                      UnitCase{"Hz", 1.0, Dim(0, 0, -1)}, UnitCase{"kHz", 1e3, Dim(0, 0, -1)},
                      UnitCase{"rad", 1.0, Dim(0, 0, 0, 0, 0, 1)},
                      UnitCase{"mrad", 1e-3, Dim(0, 0, 0, 0, 0, 1)},
                      UnitCase{"deg", kPi / 180.0, Dim(0, 0, 0, 0, 0, 1)},
                      UnitCase{"rev", 2.0 * kPi, Dim(0, 0, 0, 0, 0, 1)},
                      UnitCase{"rpm", 2.0 * kPi / 60.0, Dim(0, 0, -1, 0, 0, 1)},
                      UnitCase{"W", 1.0, Dim(1, 2, -3)}, UnitCase{"kW", 1e3, Dim(1, 2, -3)},
                      UnitCase{"J", 1.0, Dim(1, 2, -2)}, UnitCase{"V", 1.0, Dim(1, 2, -3, -1)},
                      UnitCase{"Ohm", 1.0, Dim(1, 2, -3, -2)},
                      UnitCase{"kOhm", 1e3, Dim(1, 2, -3, -2)}));

INSTANTIATE_TEST_SUITE_P(
    Compound, ParseUnitTest,
    ::testing::Values(
        UnitCase{"kN/mm", 1e6, Dim(1, 0, -2)}, UnitCase{"GN/m", 1e9, Dim(1, 0, -2)},
        UnitCase{"MN/m", 1e6, Dim(1, 0, -2)}, UnitCase{"kN/m", 1e3, Dim(1, 0, -2)},
        UnitCase{"N/m", 1.0, Dim(1, 0, -2)}, UnitCase{"m^2", 1.0, Dim(0, 2, 0)},
        UnitCase{"mm^2", 1e-6, Dim(0, 2, 0)}, UnitCase{"cm^2", 1e-4, Dim(0, 2, 0)},
        UnitCase{"m^3", 1.0, Dim(0, 3, 0)}, UnitCase{"cm^3", 1e-6, Dim(0, 3, 0)},
        UnitCase{"m^3/s", 1.0, Dim(0, 3, -1)}, UnitCase{"L/min", 1e-3 / 60.0, Dim(0, 3, -1)},
        UnitCase{"l/min", 1e-3 / 60.0, Dim(0, 3, -1)}, UnitCase{"Pa s", 1.0, Dim(1, -1, -1)},
        UnitCase{"Pa*s", 1.0, Dim(1, -1, -1)}, UnitCase{"N m", 1.0, Dim(1, 2, -2)},
        UnitCase{"N*m", 1.0, Dim(1, 2, -2)}, UnitCase{"kg/m^3", 1.0, Dim(1, -3, 0)},
        UnitCase{"rad/s", 1.0, Dim(0, 0, -1, 0, 0, 1)}, UnitCase{"1/s", 1.0, Dim(0, 0, -1)},
        UnitCase{"1/min", 1.0 / 60.0, Dim(0, 0, -1)}, UnitCase{"m^-1", 1.0, Dim(0, -1, 0)},
        UnitCase{"mm^-1", 1e3, Dim(0, -1, 0)}, UnitCase{"s^-1", 1.0, Dim(0, 0, -1)},
        UnitCase{"m^+2", 1.0, Dim(0, 2, 0)}, UnitCase{"m/s^2", 1.0, Dim(0, 1, -2)},
        // Everything after the first '/' is in the denominator.
        UnitCase{"kg/m s^2", 1.0, Dim(1, -1, -2)}, UnitCase{"kg/m/s^2", 1.0, Dim(1, -1, -2)},
        UnitCase{"cm^3/rev", 1e-6 / (2.0 * kPi), Dim(0, 3, 0, 0, 0, -1)},
        UnitCase{"  kN / mm  ", 1e6, Dim(1, 0, -2)},
        UnitCase{"N m/rad", 1.0, Dim(1, 2, -2, 0, 0, -1)}));

TEST(ParseUnit, RejectsUnknownSymbol) {
  const std::string message = InputErrorMessage([] { ParseUnit("furlong"); });
  EXPECT_NE(message.find("unknown unit symbol \"furlong\""), std::string::npos) << message;
  EXPECT_NE(message.find("invalid unit \"furlong\""), std::string::npos) << message;
}

TEST(ParseUnit, RejectsMalformedExpressions) {
  for (const char* text :
       {"",    "  ",    "cd", "k",  "T",  "kkg",  "mmin", "kh",       "k1",    "m^",
        "m^x", "m^1.5", "/s", "m/", "m*", "m**s", "(m)",  "kg/(m s)", "m^2^3", "m)"}) {
    EXPECT_THROW(ParseUnit(text), InputError) << '"' << text << '"';
  }
}

// Successful parses are memoised per thread (core/units.cpp): a failure stays a failure,
// and a text parses to the same value before and after the memo fills and is cleared.
TEST(ParseQuantity, TheMemoKeepsValuesAndFailuresAlike) {
  const Quantity first = ParseQuantity("4.44 L");
  EXPECT_THROW(ParseQuantity("4.44 furlong"), InputError);
  EXPECT_THROW(ParseQuantity("4.44 furlong"), InputError);  // not memoised as a success
  for (int i = 0; i < 10000; ++i) ParseQuantity(std::to_string(i) + " bar");  // beyond the memo's 4096
  const Quantity again = ParseQuantity("4.44 L");
  EXPECT_EQ(again.si, first.si);
  EXPECT_EQ(again.dim, first.dim);
  EXPECT_TRUE(again.has_unit);
  EXPECT_DOUBLE_EQ(ParseQuantity("9999 bar").si, 9999e5);
  EXPECT_EQ(ParseUnit("bar").scale, 1e5);
  EXPECT_THROW(ParseUnit("furlong"), InputError);
  EXPECT_THROW(ParseUnit("furlong"), InputError);
}

TEST(ParseQuantity, BareNumbersHaveNoUnit) {
  struct Case {
    const char* text;
    double value;
  };
  for (const Case& c : {Case{"-0.02", -0.02}, Case{"42", 42.0}, Case{"+3.5", 3.5}, Case{".5", 0.5},
                        Case{"5.", 5.0}, Case{"1e-3", 1e-3}, Case{"1E+3", 1e3},
                        Case{"-2.5e2", -250.0}, Case{"  7  ", 7.0}, Case{"\t0\n", 0.0}}) {
    const Quantity q = ParseQuantity(c.text);
    EXPECT_FALSE(q.has_unit) << c.text;
    EXPECT_DOUBLE_EQ(q.si, c.value) << c.text;
    EXPECT_EQ(q.dim, Dimension{}) << c.text;
  }
}

struct QuantityCase {
  const char* text;
  double si;
  Dimension dim;
};

class ParseQuantityTest : public ::testing::TestWithParam<QuantityCase> {};

TEST_P(ParseQuantityTest, SiValueAndDimension) {
  const QuantityCase& c = GetParam();
  const Quantity q = ParseQuantity(c.text);
  EXPECT_TRUE(q.has_unit) << c.text;
  EXPECT_DOUBLE_EQ(q.si, c.si) << c.text;
  EXPECT_EQ(q.dim, c.dim) << c.text << " -> " << DescribeDimension(q.dim);
}

constexpr Dimension kPressure = Dim(1, -1, -2);
constexpr Dimension kStiffness = Dim(1, 0, -2);
constexpr Dimension kVolumeFlow = Dim(0, 3, -1);
constexpr Dimension kAngle = Dim(0, 0, 0, 0, 0, 1);

INSTANTIATE_TEST_SUITE_P(
    Values, ParseQuantityTest,
    ::testing::Values(
        QuantityCase{"145 bar", 1.45e7, kPressure}, QuantityCase{"145bar", 1.45e7, kPressure},
        QuantityCase{"150bar", 1.5e7, kPressure}, QuantityCase{" 150 bar ", 1.5e7, kPressure},
        QuantityCase{"20 mbar", 2000.0, kPressure},
        QuantityCase{"1 psi", 6894.757293168361, kPressure},
        QuantityCase{"210 GPa", 2.1e11, kPressure}, QuantityCase{"2.5 MPa", 2.5e6, kPressure},
        QuantityCase{"101.325 kPa", 101325.0, kPressure},
        QuantityCase{"4.44 L", 4.44e-3, Dim(0, 3, 0)}, QuantityCase{"250 mL", 250e-6, Dim(0, 3, 0)},
        QuantityCase{"250 ml", 250e-6, Dim(0, 3, 0)}, QuantityCase{"33 cL", 0.33e-3, Dim(0, 3, 0)},
        QuantityCase{"28 cc", 28e-6, Dim(0, 3, 0)}, QuantityCase{"28 cm^3", 28e-6, Dim(0, 3, 0)},
        QuantityCase{"1e-3 m^3", 1e-3, Dim(0, 3, 0)}, QuantityCase{"46 cSt", 4.6e-5, Dim(0, 2, -1)},
        QuantityCase{"1 St", 1e-4, Dim(0, 2, -1)}, QuantityCase{"30 cP", 0.03, Dim(1, -1, -1)},
        QuantityCase{"0.04 Pa s", 0.04, Dim(1, -1, -1)},
        QuantityCase{"870 kg/m^3", 870.0, Dim(1, -3, 0)}, QuantityCase{"10 GN/m", 1e10, kStiffness},
        QuantityCase{"1 kN/mm", 1e6, kStiffness}, QuantityCase{"3 MN/m", 3e6, kStiffness},
        QuantityCase{"5 kN/m", 5e3, kStiffness}, QuantityCase{"7 N/m", 7.0, kStiffness},
        QuantityCase{"20 l/min", 20e-3 / 60.0, kVolumeFlow},
        QuantityCase{"20 L/min", 20e-3 / 60.0, kVolumeFlow},
        QuantityCase{"0.002 m^3/s", 0.002, kVolumeFlow},
        QuantityCase{"74.6 cm^2", 74.6e-4, Dim(0, 2, 0)},
        QuantityCase{"12 mm^2", 12e-6, Dim(0, 2, 0)}, QuantityCase{"0.5 m^2", 0.5, Dim(0, 2, 0)},
        QuantityCase{"3 mm", 3e-3, Dim(0, 1, 0)}, QuantityCase{"-3mm", -3e-3, Dim(0, 1, 0)},
        QuantityCase{"1.5e3 mm", 1.5, Dim(0, 1, 0)}, QuantityCase{"5 ms", 5e-3, Dim(0, 0, 1)},
        QuantityCase{"2 min", 120.0, Dim(0, 0, 1)}, QuantityCase{"1.5 h", 5400.0, Dim(0, 0, 1)},
        QuantityCase{"20 mA", 0.02, Dim(0, 0, 0, 1)},
        QuantityCase{"293.15 K", 293.15, Dim(0, 0, 0, 0, 1)},
        QuantityCase{"50 %", 0.5, Dim(0, 0, 0)}, QuantityCase{"50%", 0.5, Dim(0, 0, 0)},
        QuantityCase{"180 deg", kPi, kAngle}, QuantityCase{"1 rev", 2.0 * kPi, kAngle},
        QuantityCase{"0.5 rad", 0.5, kAngle},
        QuantityCase{"100 rad/s", 100.0, Dim(0, 0, -1, 0, 0, 1)},
        QuantityCase{"60 rpm", 2.0 * kPi, Dim(0, 0, -1, 0, 0, 1)},
        QuantityCase{"50 Hz", 50.0, Dim(0, 0, -1)}, QuantityCase{"3 1/s", 3.0, Dim(0, 0, -1)},
        QuantityCase{"2 kW", 2000.0, Dim(1, 2, -3)}, QuantityCase{"3 J", 3.0, Dim(1, 2, -2)},
        QuantityCase{"12 V", 12.0, Dim(1, 2, -3, -1)},
        QuantityCase{"4.7 kOhm", 4700.0, Dim(1, 2, -3, -2)},
        QuantityCase{"15 N m", 15.0, Dim(1, 2, -2)}, QuantityCase{"2 1", 2.0, Dim(0, 0, 0)},
        QuantityCase{"3 g", 3e-3, Dim(1, 0, 0)}, QuantityCase{"3 kg", 3.0, Dim(1, 0, 0)}));

TEST(ParseQuantity, PsiMatchesItsDefinition) {
  // lbf / in^2 with lbf = 0.45359237 kg x 9.80665 m/s^2 and in = 0.0254 m.
  EXPECT_NEAR(ParseQuantity("1 psi").si, 6894.757293168, 1e-6);
  EXPECT_DOUBLE_EQ(ParseQuantity("1 psi").si, 0.45359237 * 9.80665 / (0.0254 * 0.0254));
}

TEST(ParseQuantity, DecimalUnitsGiveTheCorrectlyRoundedValue) {
  // Exact equality, not just within a few ulps: the unit's power of ten is applied to the
  // number's text before conversion.
  EXPECT_EQ(ParseQuantity("4.44 L").si, 4.44e-3);
  EXPECT_EQ(ParseQuantity("74.6 cm^2").si, 74.6e-4);
  EXPECT_EQ(ParseQuantity("46 cSt").si, 4.6e-5);
  EXPECT_EQ(ParseQuantity("0.1 mm").si, 1e-4);
  EXPECT_EQ(ParseQuantity("20 l/min").si, 20e-3 / 60.0);
}

TEST(ParseQuantity, RejectsMalformedNumbers) {
  for (const char* text : {"abc", "", "   ", "-", "+", ".", "e5", "-e5", "inf", "nan", "bar", "--1",
                           "1.2.3", "1e", "1 2", "1e999", "0x10", "1,5"}) {
    const std::string message = InputErrorMessage([text] { ParseQuantity(text); });
    EXPECT_NE(message.find("expected a number or quantity, got \"" + std::string(text) + "\""),
              std::string::npos)
        << '"' << text << "\" -> " << message;
  }
  EXPECT_EQ(InputErrorMessage([] { ParseQuantity("abc"); }),
            "expected a number or quantity, got \"abc\"");
}

TEST(ParseQuantity, RejectsUnknownUnitNamingIt) {
  const std::string message = InputErrorMessage([] { ParseQuantity("12 furlongs"); });
  EXPECT_NE(message.find("\"12 furlongs\""), std::string::npos) << message;
  EXPECT_NE(message.find("unknown unit symbol \"furlongs\""), std::string::npos) << message;
  EXPECT_THROW(ParseQuantity("5 cd"), InputError);
  EXPECT_THROW(ParseQuantity("5 kg/(m s)"), InputError);
}

TEST(ToSi, BareNumberIsReturnedUnchanged) {
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("145"), ParseUnit("Pa")), 145.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("-0.02"), ParseUnit("m^3/s")), -0.02);
  // Even for a non-SI target unit: a bare number is SI by convention.
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("3"), ParseUnit("rad/s")), 3.0);
}

TEST(ToSi, MatchingDimensionsGiveSi) {
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("145 bar"), ParseUnit("Pa")), 1.45e7);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("20 l/min"), ParseUnit("m^3/s")), 20e-3 / 60.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("1 kN/mm"), ParseUnit("N/m")), 1e6);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("46 cSt"), ParseUnit("m^2/s")), 4.6e-5);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("50 %"), ParseUnit("1")), 0.5);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("30 cP"), ParseUnit("Pa s")), 0.03);
}

TEST(ToSi, AngleRuleConvertsCyclesToRadians) {
  EXPECT_NEAR(ToSi(ParseQuantity("10 Hz"), ParseUnit("rad/s")), 62.83185307179586, 1e-12);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("10 Hz"), ParseUnit("rad/s")), 20.0 * kPi);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("60 rpm"), ParseUnit("rad/s")), 2.0 * kPi);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("3000 rpm"), ParseUnit("1/s")), 50.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("3000 rpm"), ParseUnit("Hz")), 50.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("100 rad/s"), ParseUnit("rad/s")), 100.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("50 Hz"), ParseUnit("Hz")), 50.0);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("180 deg"), ParseUnit("rad")), kPi);
  // An angle into a dimensionless target counts cycles: half a turn.
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("180 deg"), ParseUnit("1")), 0.5);
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("2 1"), ParseUnit("rad")), 4.0 * kPi);
  // Pump displacement per revolution into a per-radian target.
  EXPECT_DOUBLE_EQ(ToSi(ParseQuantity("28 cm^3/rev"), ParseUnit("m^3/rad")), 28e-6 / (2.0 * kPi));
}

TEST(ToSi, AngleDifferenceOfTwoIsAMismatch) {
  const Quantity q = ParseQuantity("1 rad^2");
  EXPECT_THROW(ToSi(q, ParseUnit("1")), InputError);
}

TEST(ToSi, MismatchNamesBothDimensionsAndTheText) {
  EXPECT_EQ(InputErrorMessage([] { ToSi(ParseQuantity("3 mm"), ParseUnit("Pa"), "3 mm"); }),
            "expected pressure [Pa], got length [m] (\"3 mm\")");
  EXPECT_EQ(InputErrorMessage([] { ToSi(ParseQuantity("3 mm"), ParseUnit("Pa")); }),
            "expected pressure [Pa], got length [m]");
  const std::string message =
      InputErrorMessage([] { ToSi(ParseQuantity("20 l/min"), ParseUnit("m^3"), "20 l/min"); });
  EXPECT_EQ(message, "expected volume [m^3], got volume flow [m^3/s] (\"20 l/min\")");
  EXPECT_THROW(ToSi(ParseQuantity("5 kg"), ParseUnit("N")), InputError);
}

TEST(DescribeDimension, NamedDimensions) {
  struct Case {
    const char* unit;
    const char* description;
  };
  for (const Case& c : {
           Case{"1", "dimensionless [1]"},
           Case{"m", "length [m]"},
           Case{"m^2", "area [m^2]"},
           Case{"L", "volume [m^3]"},
           Case{"s", "time [s]"},
           Case{"Hz", "frequency [1/s]"},
           Case{"rad/s", "angular velocity [rad/s]"},
           Case{"g", "mass [kg]"},
           Case{"N", "force [N]"},
           Case{"bar", "pressure [Pa]"},
           Case{"L/min", "volume flow [m^3/s]"},
           Case{"cSt", "kinematic viscosity [m^2/s]"},
           Case{"cP", "dynamic viscosity [Pa s]"},
           Case{"kg/m^3", "density [kg/m^3]"},
           Case{"kN/mm", "stiffness [N/m]"},
           Case{"m/s", "velocity [m/s]"},
           Case{"N m", "torque [N m]"},
           Case{"mA", "current [A]"},
           Case{"K", "temperature [K]"},
           Case{"deg", "angle [rad]"},
       }) {
    EXPECT_EQ(DescribeDimension(ParseUnit(c.unit).dim), c.description) << c.unit;
  }
}

TEST(DescribeDimension, GenericFallback) {
  EXPECT_EQ(DescribeDimension(Dim(1, -1, -3)), "[kg m^-1 s^-3]");
  EXPECT_EQ(DescribeDimension(Dim(0, 5, 0)), "[m^5]");
  EXPECT_EQ(DescribeDimension(Dim(2, 0, 0, 1, -1, 2)), "[kg^2 A K^-1 rad^2]");
}

// Fuzz finding (fuzz/findings): the scale of a unit's high powers overflowed std::pow
// unchecked, giving NaN (psi^99/psi^99) or inf (1e-300 psi^99); both are input errors now.
TEST(ParseQuantity, OverflowingUnitScaleIsAnInputError) {
  EXPECT_THROW(ParseQuantity("1 psi^99/psi^99"), InputError);
  EXPECT_THROW(ParseQuantity("1e-300 psi^99"), InputError);
  EXPECT_THROW(ParseUnit("psi^99/psi^99"), InputError);
  EXPECT_NEAR(ParseQuantity("2 psi^2/psi^2").si, 2.0, 1e-12);
}

}  // namespace
}  // namespace hydromech::core

