#include <catch2/catch.hpp>

#include <set>

#include "morphodev/errors.hpp"
#include "morphodev/neat/rng.hpp"

using morphodev::neat::Rng;

TEST_CASE("rng: the same seed gives the same sequence, another seed another one") {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    REQUIRE(x == b.next());
    differs = differs || x != c.next();
  }
  REQUIRE(differs);
}

TEST_CASE("rng: uniform stays below 1 and at least 0, below(n) covers 0 to n-1") {
  Rng rng(7);
  std::set<std::size_t> seen;
  double lo = 1.0, hi = 0.0, sum = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
    const std::size_t k = rng.below(7);
    REQUIRE(k < 7);
    seen.insert(k);
  }
  REQUIRE(seen.size() == 7);
  REQUIRE(lo < 0.01);
  REQUIRE(hi > 0.99);
  REQUIRE(sum / 20000 == Approx(0.5).margin(0.02));
}

TEST_CASE("rng: normal draws have mean 0 and variance 1") {
  Rng rng(3);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sq += x * x;
  }
  REQUIRE(sum / n == Approx(0.0).margin(0.03));
  REQUIRE(sq / n == Approx(1.0).margin(0.05));
}

TEST_CASE("rng: state saved to JSON text continues the same sequence") {
  Rng a(11);
  for (int i = 0; i < 5; ++i) a.next();
  Rng b = Rng::from_json(nlohmann::json::parse(a.to_json().dump()));
  for (int i = 0; i < 50; ++i) REQUIRE(a.next() == b.next());
}

TEST_CASE("rng: malformed or all-zero state is refused as InputError") {
  REQUIRE_THROWS_AS(Rng::from_json(nlohmann::json::array({1, 2, 3})), morphodev::InputError);
  REQUIRE_THROWS_AS(Rng::from_json(nlohmann::json::array({0, 0, 0, 0})), morphodev::InputError);
  REQUIRE_THROWS_AS(Rng::from_json(nlohmann::json::array({1, 2, 3, "x"})), morphodev::InputError);
}
