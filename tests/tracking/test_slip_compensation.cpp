// The cornering slip compensation's estimator (slip_compensation.hpp) on its own: what it
// learns from, how fast, its bounds, and what it ignores.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "slip_compensation.hpp"

using fourws::tracking::detail::SlipCompensation;

namespace {

constexpr double kDt = 0.02;

// Steps the estimator n times with the same error and phi; returns the last offset.
double feed(SlipCompensation& s, int n, double e, double phi) {
  double offset = 0.0;
  for (int k = 0; k < n; ++k) offset = s.update(e, phi);
  return offset;
}

}  // namespace

// Off (time constant 0) it never aims beside the reference.
TEST(SlipCompensation, OffLearnsNothing) {
  SlipCompensation s(0.0, kDt);
  EXPECT_EQ(feed(s, 500, 0.002, 0.5), 0.0);
  EXPECT_EQ(s.gain(), 0.0);
}

// In a steady turn a steady error is taken up as fast as an integrator with the time
// constant would (times phi^2 / (kPhiScale^2 + phi^2): sharp turns at the full rate, gentle
// ones slowly): after T the offset has the error's sign and that share of its size, and it
// grows on while the error stays.
TEST(SlipCompensation, SteadyTurnLearnsLikeAnIntegrator) {
  for (double T : {0.5, 1.0, 3.0}) {
    for (double phi : {0.3, -0.8}) {
      for (double e : {0.002, -0.001}) {
        SlipCompensation s(T, kDt);
        feed(s, 50, 0.0, phi);  // the turn becomes steady, nothing to learn
        EXPECT_EQ(s.gain(), 0.0);
        const double after_T = feed(s, static_cast<int>(std::lround(T / kDt)), e, phi);
        const double share = phi * phi / (SlipCompensation::kPhiScale * SlipCompensation::kPhiScale + phi * phi);
        // (the offset uses phi's 0.3 s mean, within 2 % of phi by then)
        EXPECT_NEAR(after_T, share * e, 0.02 * std::abs(e)) << T << " " << phi << " " << e;
        const double later = feed(s, 10, e, phi);
        EXPECT_GT(std::abs(later), std::abs(after_T));
        // The aim offset is k times phi's recent mean, here within 2 % of phi.
        const double g = s.gain();
        EXPECT_NEAR(s.update(0.0, phi), g * phi, 0.02 * std::abs(g * phi));
      }
    }
  }
}

// A large error (a corner's transient) counts as kMaxError, and the offset never passes
// kMaxOffset however long the error lasts.
TEST(SlipCompensation, BoundedOffsetAndLearningRate) {
  SlipCompensation s(1.0, kDt);
  feed(s, 50, 0.0, 2.0);
  const double one_second = feed(s, 50, 0.5, 2.0);
  EXPECT_NEAR(one_second, SlipCompensation::kMaxError, 0.01 * SlipCompensation::kMaxError);
  const double long_after = feed(s, 5000, 0.5, 2.0);
  EXPECT_NEAR(long_after, SlipCompensation::kMaxOffset, 1e-9);
  // A sharper turn of the same gain would aim further: it is bounded too, and the gain learnt
  // at 2 stays.
  const double g = s.gain();
  EXPECT_LE(std::abs(s.update(0.0, 4.0)), SlipCompensation::kMaxOffset + 1e-15);
  EXPECT_LE(std::abs(s.update(0.0, -5.0)), SlipCompensation::kMaxOffset + 1e-15);
  EXPECT_EQ(s.gain(), g);
}

// While phi changes (a corner's entry and exit, where the error comes from the steering's
// motion) nothing is learnt; standing (phi 0) aims nowhere but keeps the gain, which the next
// turn uses at once.
TEST(SlipCompensation, LearnsOnlyInSteadyTurnsAndKeepsTheGain) {
  SlipCompensation s(1.0, kDt);
  feed(s, 100, 0.0, 0.4);
  for (int k = 0; k < 200; ++k) s.update(0.002, k % 2 == 0 ? 0.2 : 0.6);  // swinging
  EXPECT_EQ(s.gain(), 0.0);
  s.reset();
  for (int k = 0; k < 40; ++k) s.update(0.002, 0.05 * k);  // entering a turn: 0 to 2 in 0.8 s
  EXPECT_EQ(s.gain(), 0.0);
  s.reset();
  feed(s, 50, 0.0, 0.5);
  const double learnt = feed(s, 100, 0.002, 0.5);
  ASSERT_GT(learnt, 0.003);  // 2 s of 2 mm at 96 % of the rate
  ASSERT_LT(learnt, SlipCompensation::kMaxOffset);
  const double g = s.gain();
  EXPECT_EQ(feed(s, 100, 0.004, 0.0), 0.0);  // standing: no offset, no learning
  EXPECT_EQ(s.gain(), g);
  // The turn again: the offset follows phi's mean back within the window, with the same gain.
  const double first = s.update(0.0, 0.5);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 0.1 * learnt);
  EXPECT_NEAR(feed(s, 50, 0.0, 0.5), learnt, 0.05 * learnt);
  EXPECT_EQ(s.gain(), g);
  s.reset();
  EXPECT_EQ(s.gain(), 0.0);
  EXPECT_EQ(s.update(0.0, 0.5), 0.0);
}

// Bad input (a NaN error or phi) gives no offset and leaves the gain as it was.
TEST(SlipCompensation, NonFiniteInputIsIgnored) {
  SlipCompensation s(1.0, kDt);
  feed(s, 50, 0.0, 0.5);
  feed(s, 50, 0.002, 0.5);
  const double g = s.gain();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.update(nan, 0.5), 0.0);
  EXPECT_EQ(s.update(0.001, nan), 0.0);
  EXPECT_EQ(s.update(0.001, std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(s.gain(), g);
  EXPECT_TRUE(std::isfinite(s.update(0.0, 0.5)));
}
