// Direction conventions (docs/design.md §2) and the built-in samplings.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "btf/directions.hpp"
#include "core/error.hpp"

using namespace vkbtf;

TEST_CASE("directions: the frame of docs/design.md §2", "[btf]") {
  auto v = Direction{90, 0}.vec();
  CHECK(v.x == Approx(1).margin(1e-12));
  CHECK(v.y == Approx(0).margin(1e-12));
  v = Direction{90, 90}.vec();
  CHECK(v.y == Approx(1).margin(1e-12));
  CHECK(Direction{0, 123}.vec().z == Approx(1));
  const Direction d = Direction::from_vec({-1, -1, std::sqrt(2.0)});
  CHECK(d.theta_deg == Approx(45));
  CHECK(d.phi_deg == Approx(225));
  CHECK(Direction::normalised(30, -30).phi_deg == Approx(330));
  CHECK(Direction::normalised(0, 77).phi_deg == 0);
}

TEST_CASE("directions: built-in samplings have the documented rings", "[btf]") {
  const auto b = bonn81();
  REQUIRE(b.size() == 81);
  std::multiset<double> thetas;
  for (const auto& d : b) thetas.insert(d.theta_deg);
  CHECK(thetas.count(0) == 1);
  CHECK(thetas.count(15) == 6);
  CHECK(thetas.count(30) == 12);
  CHECK(thetas.count(45) == 18);
  CHECK(thetas.count(60) == 20);
  CHECK(thetas.count(75) == 24);
  CHECK(b.integer_angles());
  const auto u = ubo151();
  REQUIRE(u.size() == 151);
  CHECK_FALSE(u.integer_angles());
  REQUIRE(u.find(52.5, 7.5).has_value());
  CHECK(test13().size() == 13);
  CHECK_THROWS_AS(sampling_by_name("bonn80"), Error);
}

TEST_CASE("directions: find matches within tolerance, nearest by angle", "[btf]") {
  const auto b = bonn81();
  auto i = b.find(75, 345);
  REQUIRE(i.has_value());
  CHECK(b[*i].phi_deg == Approx(345));
  CHECK(b.find(75, 345.04).has_value());
  CHECK_FALSE(b.find(75, 345.2).has_value());
  CHECK(b.find(75, -15.0).value() == *i);  // negative azimuth is the same direction
  CHECK(b[b.nearest({74, 344})].phi_deg == Approx(345));
  CHECK_THROWS_AS(DirectionSet("bad", {{95, 0}}), Error);
  CHECK_THROWS_AS(DirectionSet("nan", {{std::nan(""), 0}}), Error);
}
