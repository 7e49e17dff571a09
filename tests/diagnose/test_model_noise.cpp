// The likelihood with the model's variance beside the measurement's (diagnose/model_noise.h)
// against its closed forms: with no model variance, BIC differences are those of
// n ln(SSE/n); with a constant model variance V the profiled measurement variance is
// mean(r^2) - V, or zero when the model's variance alone exceeds the residuals.
#include "diagnose/model_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fe2dem {
namespace {

// Residuals r; those beyond 1 are held out (not part of the likelihood).
Evaluation residuals(const std::vector<double>& r) {
  Evaluation e;
  for (std::size_t i = 0; i < r.size(); ++i) {
    Residual x;
    x.r = r[i];
    x.heldout = std::abs(r[i]) > 1;
    e.residuals.push_back(x);
  }
  return e;
}

TEST(NoisyBic, WithoutModelVarianceDiffersFromTheClassicalBicByAConstant) {
  const Evaluation a = residuals({0.1, -0.2, 0.05, 0.3, -0.1, 0.02, 7.0});  // the 7.0 is held out
  const Evaluation b = residuals({0.01, -0.02, 0.03, -0.01, 0.02, 0.01, 7.0});
  const auto classical = [](const std::vector<double>& r, int k) {
    double sse = 0;
    for (double x : r) sse += x * x;
    return r.size() * std::log(sse / r.size()) + k * std::log(double(r.size()));
  };
  const double da = noisy_bic(a, {}, 3) - noisy_bic(b, {}, 4);
  const double dc = classical({0.1, -0.2, 0.05, 0.3, -0.1, 0.02}, 3) - classical({0.01, -0.02, 0.03, -0.01, 0.02, 0.01}, 4);
  EXPECT_NEAR(da, dc, 1e-9);
}

TEST(NoisyBic, ProfilesTheMeasurementVarianceBesideAConstantModelVariance) {
  const std::vector<double> r = {0.3, -0.1, 0.2, -0.25, 0.15, -0.05};
  double mean2 = 0;
  for (double x : r) mean2 += x * x / r.size();
  const Evaluation e = residuals(r);
  const double V = 0.01;
  double sigma = 0;
  const double b = noisy_bic(e, std::vector<double>(r.size(), V), 2, &sigma);
  EXPECT_NEAR(sigma * sigma, mean2 - V, 1e-9);
  const double n = r.size();
  EXPECT_NEAR(b, n * std::log(2 * M_PI * mean2) + n + 2 * std::log(n), 1e-8);
  // The model's variance alone exceeds the residuals: nothing is left for the measurement.
  noisy_bic(e, std::vector<double>(r.size(), 2 * mean2), 2, &sigma);
  EXPECT_LT(sigma, 1e-6);
}

}  // namespace
}  // namespace fe2dem
