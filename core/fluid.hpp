#pragma once
// A named fluid definition shared by the hydraulic components of a netlist
// ("fluids": {"oil": {...}}, referenced by "fluid": "oil").
#include <cmath>
#include <string>

#include "core/ad.hpp"

namespace hydromech::core {

enum class LiquidBulkModel {
  kConstant,        // beta_l
  kSecant,          // K = K0 + m P (3.17); the tangent modulus used in dp/dt is (3.23)
  kTangent,         // beta = (K0 + m P)^2 / K0 (3.23)
  kTangentTrueStrain  // beta = K0 (1 + (m-1) P/K0)(1 + m P/K0) (3.28)
};

enum class AirModel {
  kNone,        // beta_e = liquid modulus
  kCho,         // effective modulus with entrained air (3.49)
  kChoExp       // the variant keeping exp(-P/beta_l) (3.48)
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
      case LiquidBulkModel::kTangent: {
        const T k = K0 + m * p;
        return k * k / K0;
      }
      case LiquidBulkModel::kTangentTrueStrain:
        return K0 * (1.0 + (m - 1.0) * p / K0) * (1.0 + m * p / K0);
    }
    return T(beta_l);
  }

  /// Effective bulk modulus at gauge pressure p (3.49, Cho et al.; 3.48 with exp(-P/beta_l)).
  /// Below -0.9 P0 the pressure is clamped for the air term so that cavitating
  /// states stay finite while the solver iterates.
  template <typename T>
  T EffectiveBulkModulus(const T& p) const {
    const T bl = LiquidBulkModulus(p);
    if (air == AirModel::kNone || R == 0.0) return bl;
    const T pc = p < -0.9 * P0 ? T(-0.9 * P0) : p;
    const T ratio = pow(1.0 + pc / P0, 1.0 / gamma);
    if (air == AirModel::kCho) {
      return bl * (R + ratio) / (R * bl / (gamma * (pc + P0)) + ratio);
    }
    const T e = exp(-pc / bl);
    return bl * (R + ratio * e) / (R * bl / (gamma * (pc + P0)) + ratio * e);
  }
};

}  // namespace hydromech::core
