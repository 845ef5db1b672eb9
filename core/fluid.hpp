#pragma once
// A named fluid definition shared by the hydraulic components of a netlist
// ("fluids": {"oil": {...}}, referenced by "fluid": "oil").
#include <cmath>
#include <string>

#include "core/ad.hpp"

namespace hydromech::core {

/// The liquid (air-free) bulk modulus used in dp/dt = beta/V (q - dV/dt). The three
/// pressure-dependent models share the secant law K = K0 + m P (3.17) and differ in
/// which modulus of it is used (fig. 3.3: K below the two tangent forms).
enum class LiquidBulkModel {
  kConstant,        // beta = beta_l
  kSecant,          // beta = K = K0 + m P (3.17): the secant modulus itself, a linear approximation
  kTangent,         // beta = (K0 + m P)^2 / K0 (3.23): tangent of (3.17), engineering strain
  kTangentTrueStrain  // beta = K0 (1 + (m-1) P/K0)(1 + m P/K0) (3.28): tangent, true strain
};

enum class AirModel {
  kNone,        // beta_e = liquid modulus
  kCho,         // effective modulus with entrained air (3.49, Cho et al.)
  kChoExp       // the variant keeping the liquid's compression exp(-P/beta_l) (3.48)
};

struct Fluid {
  std::string name = "oil";
  double rho = 876.0;       // kg/m^3 (table 4.1)
  double nu = 46e-6;        // m^2/s at T0 (46 cSt at 40 C)
  double lambda = 0.0;      // 1/K, viscosity-temperature coefficient (3.63)
  double T = 313.15;        // K, oil temperature
  double T0 = 313.15;       // K, reference temperature of nu
  double beta_l = 1.8e9;    // Pa (table 4.1)
  double K0 = 1.8e9;        // Pa, for the pressure-dependent liquid models
  double m = 5.6;           // 1, pressure coefficient of the secant modulus (3.17)
  double R = 0.0;           // 1, air volume fraction at atmospheric pressure
  double gamma = 1.4;       // 1, polytropic index of the air
  double P0 = 101325.0;     // Pa, atmospheric pressure
  LiquidBulkModel liquid = LiquidBulkModel::kConstant;
  AirModel air = AirModel::kCho;

  /// Dynamic viscosity mu = rho nu exp(-lambda (T - T0)) (3.63).
  double Mu() const { return rho * nu * std::exp(-lambda * (T - T0)); }

  /// Liquid (air-free) bulk modulus at gauge pressure p.
  template <typename T>
  T LiquidBulkModulus(const T& p) const {
    switch (liquid) {
      case LiquidBulkModel::kConstant:
        return T(beta_l);
      case LiquidBulkModel::kSecant:
        return K0 + m * p;
      case LiquidBulkModel::kTangent: {
        const T k = K0 + m * p;
        return k * k / K0;
      }
      case LiquidBulkModel::kTangentTrueStrain:
        return K0 * (1.0 + (m - 1.0) * p / K0) * (1.0 + m * p / K0);
    }
    return T(beta_l);
  }

  /// Relative liquid volume Vl/Vl0 at gauge pressure p: exp(-p/beta_l) for a constant
  /// modulus (3.46), 1 - p/(K0 + m p) for the secant law (3.22) that all three
  /// pressure-dependent models derive from.
  template <typename T>
  T LiquidVolumeRatio(const T& p) const {
    if (liquid == LiquidBulkModel::kConstant) return exp(-p / beta_l);
    return 1.0 - p / (K0 + m * p);
  }

  /// Effective bulk modulus at gauge pressure p with entrained air, R = Vg0/Vl0,
  /// ratio = (1 + P/P0)^(1/gamma) (adiabatic air 3.40-3.44, beta_g = gamma (P + P0) 3.43):
  ///   (3.49)  beta_e = beta_l (R + ratio) / (R beta_l/(gamma (P+P0)) + ratio)
  ///   (3.48)  the same with ratio * exp(-P/beta_l) in place of ratio (liquid volume 3.46;
  ///           for the pressure-dependent liquid models the relative volume 3.22).
  /// beta_l is the liquid model's modulus at p. These are the printed forms.
  /// Substituting (3.43), (3.44), (3.46) into (3.47) literally gives one more R in the
  /// denominator, R (1 + beta_l/beta_g); the printed forms drop that R * 1 against
  /// R beta_l/beta_g, a relative difference below beta_g/beta_l = gamma (P+P0)/beta_l
  /// (4e-3 at 5 MPa; tested in fluid_test.cpp). R = 0 gives beta_l; P -> inf tends to beta_l.
  /// Below -0.9 P0 the pressure is clamped for the air term so that cavitating
  /// states stay finite while the solver iterates.
  template <typename T>
  T EffectiveBulkModulus(const T& p) const {
    const T bl = LiquidBulkModulus(p);
    if (air == AirModel::kNone || R == 0.0) return bl;
    const T pc = p < -0.9 * P0 ? T(-0.9 * P0) : p;
    T ratio = pow(1.0 + pc / P0, 1.0 / gamma);
    if (air == AirModel::kChoExp) ratio = ratio * LiquidVolumeRatio(pc);
    return bl * (R + ratio) / (R * bl / (gamma * (pc + P0)) + ratio);
  }
};

}  // namespace hydromech::core
