// State predictor model: configuration checks, encodings, float references and
// the epsilon bound of docs/numerics.md §9.6 on random inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "specvla/state_predictor.hpp"
#include "specvla/wide_mul.hpp"
#include "state_predictor_configs.hpp"
#include "tb_seeds.hpp"

namespace sp = specvla::sp;

namespace {

sp::RealConfig random_config(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sp::RealConfig rc;
  for (int k = 0; k < sp::DIMS; ++k) {
    const double lo = -1.9 + 1.8 * u(rng);
    const double hi = lo + 0.01 + (1.99 - lo - 0.01) * u(rng);
    rc.a_low[k] = lo;
    rc.a_high[k] = hi;
    // sigma from 0.02 to 1, but keep c = 1/(sigma * range) representable.
    rc.sigma[k] = std::max(0.02 + 0.98 * u(rng), 1.0 / (4000.0 * (hi - lo)));
  }
  rc.t_s = 10.0 * u(rng);
  rc.t_d = 0.5 * u(rng);
  return rc;
}

template <class F>
void expect_invalid(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(StatePredictorModel, ConfigValidation) {
  auto bad = [](auto mutate, const std::string& needle) {
    sp::RealConfig rc = specvla::tb::sp::example_config();
    mutate(rc);
    expect_invalid([&] { sp::Config::from_real(rc); }, needle);
  };
  bad([](sp::RealConfig& r) { r.sigma[2] = 0.0; }, "sigma[2]");
  bad([](sp::RealConfig& r) { r.sigma[0] = -1.0; }, "sigma[0]");
  bad([](sp::RealConfig& r) { r.sigma[1] = NAN; }, "non-finite");
  bad([](sp::RealConfig& r) { r.a_high[3] = r.a_low[3]; }, "a_high[3]");
  bad([](sp::RealConfig& r) { r.a_low[4] = INFINITY; }, "non-finite");
  bad([](sp::RealConfig& r) { r.a_high[6] = 2.5; }, "Q1.14");
  bad([](sp::RealConfig& r) { r.a_low[6] = -2.5; }, "Q1.14");
  bad([](sp::RealConfig& r) { r.sigma[0] = 1e-3; r.a_low[0] = -0.01; r.a_high[0] = 0.01; }, "UQ12.12");
  bad([](sp::RealConfig& r) { r.t_s = -1.0; }, "t_s");
  bad([](sp::RealConfig& r) { r.t_s = NAN; }, "t_s");
  bad([](sp::RealConfig& r) { r.t_d = -0.1; }, "t_d");
  bad([](sp::RealConfig& r) { r.t_d = INFINITY; }, "t_d");
  EXPECT_NO_THROW(sp::Config::from_real(specvla::tb::sp::example_config()));
}

TEST(StatePredictorModel, BadRuntimeInputs) {
  const sp::Config cfg = sp::Config::from_real(specvla::tb::sp::example_config());
  std::array<double, 7> a{}, b{};
  a[3] = NAN;
  expect_invalid([&] { sp::verify(cfg, a, b); }, "not finite");
  expect_invalid([&] { sp::predict_state(cfg, 0, {0, 0, 0}, {}); }, "gripper_state");
  expect_invalid([&] { sp::predict_state(cfg, 1, {0, NAN, 0}, {}); }, "not finite");
  expect_invalid([&] { sp::predict_state(cfg, -1, {0, 0, 0}, {{0, 0, INFINITY}}); }, "not finite");
}

TEST(StatePredictorModel, Encodings) {
  // Hand-computed values (2^26 = 67108864, 2^13 = 8192).
  EXPECT_EQ(sp::encode_ts(5.0), 5ull * 67108864ull);         // exact: accept iff dist < 5
  EXPECT_EQ(sp::encode_ts(0.0), 0u);                          // never accept
  EXPECT_EQ(sp::encode_ts(1.0 + std::ldexp(1.0, -30)), 67108865ull);  // ceil
  EXPECT_EQ(sp::encode_ts(1e9), sp::THR_MAX);
  EXPECT_EQ(sp::encode_td(0.25), 2048ull * 2048ull + 1);      // near iff D <= (0.25 m)^2
  EXPECT_EQ(sp::encode_td(0.0), 1u);                          // near iff D == 0
  // 0.2 * 8192 = 1638.4000000000000909...: x^2 = 2684354.56..., floor + 1.
  EXPECT_EQ(sp::encode_td(0.2), 2684355u);
  EXPECT_EQ(sp::encode_td(1e6), sp::THR_MAX);
  EXPECT_EQ(sp::encode_coef(1.0), 4096u);
  EXPECT_EQ(sp::encode_coef(0.5 / 4096), 1u);                 // half away from zero
  EXPECT_THROW(sp::encode_coef(4096.0), std::invalid_argument);
  // encode_td on random thresholds: td-1 <= x^2 < td, checked in long double
  // with the exact product (x has <= 53 significant bits, long double 64).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  for (int i = 0; i < 10000; ++i) {
    const double t = u(rng);
    const uint64_t td = sp::encode_td(t);
    const long double x = std::ldexp(static_cast<long double>(t), 13);
    const long double lo = static_cast<long double>(td - 1), hi = static_cast<long double>(td);
    ASSERT_LE(lo, x * x + 1.0L) << t;  // loose: long double x*x is itself rounded
    ASSERT_GT(hi, x * x - 1.0L) << t;
    ASSERT_EQ(td - 1, static_cast<uint64_t>(std::floor(x * x))) << fmt::format("t_d = {:.17g}", t);
  }
}

// The portable 64 x 64 -> 128 product behind encode_td: hand values, and where
// the compiler offers unsigned __int128, random operands against it.
TEST(StatePredictorModel, WideMulExact) {
  constexpr uint64_t MAX = ~uint64_t{0};
  static_assert(specvla::mul_64x64(MAX, MAX).hi == MAX - 1 && specvla::mul_64x64(MAX, MAX).lo == 1,
                "(2^64-1)^2 = 2^128 - 2^65 + 1");
  static_assert(specvla::mul_64x64(uint64_t{1} << 32, uint64_t{1} << 32).hi == 1, "2^64");
  static_assert(specvla::mul_64x64(uint64_t{1} << 32, uint64_t{1} << 32).lo == 0, "2^64");
  const specvla::U128 v{0x0123456789abcdefull, 0xfedcba9876543210ull};
  EXPECT_EQ(specvla::shr_low64(v, 0), v.lo);
  EXPECT_EQ(specvla::shr_low64(v, 4), 0xffedcba987654321ull);
  EXPECT_EQ(specvla::shr_low64(v, 64), v.hi);
  EXPECT_EQ(specvla::shr_low64(v, 68), 0x00123456789abcdeull);
  EXPECT_EQ(specvla::shr_low64(v, 127), 0u);
  EXPECT_EQ(specvla::shr_low64(v, 128), 0u);
#ifdef __SIZEOF_INT128__
  for (const uint64_t seed : specvla::tb::seeds(11, 1)) {
    fmt::print("WideMulExact seed {}\n", seed);
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 100000; ++i) {
      const uint64_t a = rng() >> (rng() % 64), b = rng() >> (rng() % 64);
      const int sh = static_cast<int>(rng() % 130);
      const unsigned __int128 ref = static_cast<unsigned __int128>(a) * b;
      const specvla::U128 got = specvla::mul_64x64(a, b);
      const auto at = [&] { return fmt::format("seed {} a {} b {} shift {}", seed, a, b, sh); };
      ASSERT_EQ(got.hi, static_cast<uint64_t>(ref >> 64)) << at();
      ASSERT_EQ(got.lo, static_cast<uint64_t>(ref)) << at();
      ASSERT_EQ(specvla::shr_low64(got, sh), sh >= 128 ? 0 : static_cast<uint64_t>(ref >> sh)) << at();
    }
  }
#endif
}

TEST(StatePredictorModel, FloatReferencesByHand) {
  const sp::RealConfig rc = specvla::tb::sp::example_config();
  std::array<double, 7> a{}, b{};
  EXPECT_EQ(sp::verify_distance_float(rc, a, a), 0.0);
  // Dimension 0 from A_low to A_high: normalized difference 1, weight 1/sigma.
  a[0] = rc.a_low[0];
  b[0] = rc.a_high[0];
  EXPECT_NEAR(sp::verify_distance_float(rc, a, b), 1.0 / rc.sigma[0], 1e-12);
  // Beyond the bounds the action is clipped: same distance.
  a[0] = rc.a_low[0] - 3.0;
  b[0] = rc.a_high[0] + 7.0;
  EXPECT_NEAR(sp::verify_distance_float(rc, a, b), 1.0 / rc.sigma[0], 1e-12);
  // Algorithm 1: open gripper, nothing near -> inactive; closed -> active.
  EXPECT_FALSE(sp::predict_state_float(rc, -1, {0, 0, 0}, {}));
  EXPECT_TRUE(sp::predict_state_float(rc, 1, {0, 0, 0}, {}));
  EXPECT_FALSE(sp::predict_state_float(rc, -1, {0, 0, 0}, {{0.3, 0, 0}}));
  EXPECT_TRUE(sp::predict_state_float(rc, -1, {0, 0, 0}, {{0.3, 0, 0}, {0, 0.1, 0.1}}));
}

TEST(StatePredictorModel, FixedMatchesHandComputedRaw) {
  sp::Config cfg;
  cfg.coef = {4096, 8192, 1, 0, 100, 4096, 16777215};
  cfg.ts = 1000;
  cfg.td = 50;
  sp::ActionRaw p{100, -100, 32767, 5, 0, -32768, 1}, e{-100, -100, -32768, 9, 0, 32767, 0};
  const uint64_t want = 200ull * 4096 + 0 + 65535ull * 1 + 0 + 0 + 65535ull * 4096 + 16777215ull;
  EXPECT_EQ(sp::verify_dist_raw(cfg, p, e), want);
  EXPECT_FALSE(sp::verify_raw(cfg, p, e).accept);
  EXPECT_EQ(sp::sq_dist_raw({1, 2, 3}, {4, 6, 3}), 25u);
  auto r = sp::predict_state_raw(cfg, false, {0, 0, 0}, {{7, 0, 0}, {5, 5, 0}, {-32768, 32767, 100}});
  EXPECT_EQ(r.near_count, 1);  // 7^2 = 49 < 50 is near; 5^2 + 5^2 = 50 is not
  EXPECT_TRUE(r.active);
  EXPECT_EQ(r.min_dist_raw, 49u);
  auto z = sp::predict_state_raw(cfg, false, {0, 0, 0}, {});
  EXPECT_FALSE(z.active);
  EXPECT_EQ(z.min_dist_raw, sp::DIST_MAX);
}

// §9.6: decisions of the fixed-point datapath and of the float formulas differ
// only when the float distance is within epsilon of the threshold; the distance
// itself is within epsilon too.
TEST(StatePredictorModel, EpsilonBoundVerify) {
  uint64_t total = 0, mismatches = 0, borderline = 0;
  double worst_ratio = 0.0;
  for (uint64_t seed : specvla::tb::seeds(1000, 20)) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int c = 0; c < 50; ++c) {
      sp::RealConfig rc = random_config(rng);
      const double eps = sp::verify_epsilon(rc);
      for (int i = 0; i < 200; ++i) {
        std::array<double, 7> p{}, e{};
        for (int k = 0; k < 7; ++k) {
          const double lo = rc.a_low[k], hi = rc.a_high[k], w = hi - lo;
          p[k] = lo - 0.1 * w + 1.2 * w * u(rng);  // some beyond the bounds
          e[k] = (u(rng) < 0.5) ? p[k] + 0.05 * w * (u(rng) - 0.5) : lo + w * u(rng);
        }
        const double df = sp::verify_distance_float(rc, p, e);
        if (i % 2 == 0) {  // put the threshold right at the float distance +- 2 eps
          rc.t_s = std::max(0.0, df + 2.0 * eps * (2.0 * u(rng) - 1.0));
        }
        const sp::Config cfg = sp::Config::from_real(rc);
        const auto fx = sp::verify(cfg, p, e);
        const double err = std::fabs(fx.dist - df);
        worst_ratio = std::max(worst_ratio, err / eps);
        ASSERT_LE(err, eps + 1e-9) << fmt::format("seed {} cfg {} vec {}: |{} - {}| > eps {}", seed, c, i, fx.dist,
                                                   df, eps);
        const bool ff = df < rc.t_s;
        ++total;
        if (std::fabs(df - rc.t_s) <= eps) ++borderline;
        if (ff != fx.accept) {
          ++mismatches;
          ASSERT_LE(std::fabs(df - rc.t_s), eps + 1e-9)
              << fmt::format("seed {} cfg {} vec {}: decision differs with dist {} t_s {} eps {}", seed, c, i, df,
                             rc.t_s, eps);
        }
      }
    }
  }
  fmt::print("verify eps: {} vectors, {} within eps of T_s, {} decision differences (all within eps), "
             "max |err|/eps = {:.3f}\n",
             total, borderline, mismatches, worst_ratio);
  EXPECT_GT(borderline, 0u);  // the test did probe the boundary
}

TEST(StatePredictorModel, EpsilonBoundState) {
  const double eps = sp::state_epsilon();
  uint64_t total = 0, mismatches = 0, borderline = 0;
  double worst_ratio = 0.0;
  for (uint64_t seed : specvla::tb::seeds(2000, 20)) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-2.0, 2.0), v(0.0, 1.0);
    sp::RealConfig rc = specvla::tb::sp::example_config();
    for (int i = 0; i < 20000; ++i) {
      const std::array<double, 3> g{u(rng), u(rng), u(rng)};
      std::array<double, 3> o{};
      for (int k = 0; k < 3; ++k) o[k] = g[k] + 0.6 * (v(rng) - 0.5);
      const double df = sp::state_distance_float(g, o);
      rc.t_d = (i % 2 == 0) ? std::max(0.0, df + 2.0 * eps * (2.0 * v(rng) - 1.0)) : 0.4 * v(rng);
      const sp::Config cfg = sp::Config::from_real(rc);
      const auto fx = sp::predict_state(cfg, -1, g, {o});
      const double dx = std::sqrt(std::ldexp(static_cast<double>(fx.min_dist_raw), -sp::STATE_DIST_FRAC));
      worst_ratio = std::max(worst_ratio, std::fabs(dx - df) / eps);
      ASSERT_LE(std::fabs(dx - df), eps + 1e-12) << fmt::format("seed {} vec {}", seed, i);
      const bool ff = sp::predict_state_float(rc, -1, g, {o});
      ++total;
      if (std::fabs(df - rc.t_d) <= eps) ++borderline;
      if (ff != fx.active) {
        ++mismatches;
        ASSERT_LE(std::fabs(df - rc.t_d), eps + 1e-12)
            << fmt::format("seed {} vec {}: state differs with distance {} t_d {}", seed, i, df, rc.t_d);
      }
    }
  }
  fmt::print("state eps = {:.3e} m: {} objects, {} within eps of T_d, {} decision differences (all within eps), "
             "max |err|/eps = {:.3f}\n",
             eps, total, borderline, mismatches, worst_ratio);
  EXPECT_GT(borderline, 0u);
}

TEST(StatePredictorModel, HostEntryPointsMatchRaw) {
  const sp::Config cfg = sp::Config::from_real(specvla::tb::sp::example_config());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int i = 0; i < 1000; ++i) {
    const std::array<double, 3> g{u(rng), u(rng), u(rng)};
    std::vector<std::array<double, 3>> objs(i % 5);
    std::vector<sp::CoordRaw> raw;
    for (auto& o : objs) {
      o = {g[0] + 0.1 * u(rng), g[1] + 0.1 * u(rng), u(rng)};
      raw.push_back(sp::coords_to_fixed(o));
    }
    const auto a = sp::predict_state(cfg, i % 2 ? 1 : -1, g, objs);
    const auto b = sp::predict_state_raw(cfg, i % 2, sp::coords_to_fixed(g), raw);
    ASSERT_EQ(a.active, b.active);
    ASSERT_EQ(a.near_count, b.near_count);
    ASSERT_EQ(a.min_dist_raw, b.min_dist_raw);
  }
  // Saturation: coordinates beyond +-4 m clamp to the s16 range.
  EXPECT_EQ(sp::coord_to_fixed(10.0), sp::IN_MAX);
  EXPECT_EQ(sp::coord_to_fixed(-10.0), sp::IN_MIN);
  EXPECT_EQ(sp::action_to_fixed(1.0, -100, 100), 100);
  EXPECT_EQ(sp::action_to_fixed(-1.0, -100, 100), -100);
}

// The fast conversion equals the plain definition clamp(llround(x * 2^frac)).
TEST(StatePredictorModel, ConversionEqualsLlround) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::uniform_int_distribution<int> n(-70000, 70000);
  auto ref = [](double x, int frac) {
    const double s = std::ldexp(x, frac);
    if (s >= sp::IN_MAX) return sp::IN_MAX;
    if (s <= sp::IN_MIN) return sp::IN_MIN;
    return static_cast<int>(std::llround(s));
  };
  for (int i = 0; i < 200000; ++i) {
    // Uniform values, exact halves and their neighbours, tiny values.
    double x = u(rng);
    if (i % 4 == 1) x = std::ldexp(n(rng) + 0.5, -13);
    if (i % 4 == 2) x = std::nextafter(std::ldexp(n(rng) + 0.5, -14), (i & 8) ? 10.0 : -10.0);
    if (i % 4 == 3) x = std::ldexp(u(rng), -20);
    ASSERT_EQ(sp::coord_to_fixed(x), ref(x, 13)) << fmt::format("{:.17g}", x);
    ASSERT_EQ(sp::action_to_fixed(x, sp::IN_MIN, sp::IN_MAX), ref(x, 14)) << fmt::format("{:.17g}", x);
  }
  EXPECT_EQ(sp::coord_to_fixed(0.49999999999999994 / 8192), 0);
  EXPECT_EQ(sp::coord_to_fixed(-0.5 / 8192), -1);
  EXPECT_EQ(sp::coord_to_fixed(0.5 / 8192), 1);
}
