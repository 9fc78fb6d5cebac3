// scenarios/ore_on_rubber_liner.toml, shortened, through the real program:
// the liner carries the ore's weight.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/program.hpp"
#include "support/scenario_texts.hpp"

namespace {

using namespace gfem_test;

constexpr double kG = 9.81;
constexpr double kOreDensity = 2367.0, kOreRadius = 0.01;      // kg/m3, m: the scenario's ore
constexpr double kLinerDensity = 1150.0;                       // kg/m3
constexpr double kLinerHeight = 0.06, kLinerArea = 0.4 * 0.4;  // m, m2; its base at z = 0

}  // namespace

TEST_CASE("ore resting on the rubber liner: the liner's mean sigma_zz is minus the ore's weight per area and half its own",
          "[solid][scenario]") {  // not [cli]: one thread, nothing for TSan to see
  // For a body at rest, integral of sigma dV = sum of x (x) f over its
  // surface and body forces. Its zz part, with the base at z = 0 taking the
  // supports' reactions, free sides, and the ore's weight W on the top at
  // z = H: V mean(sigma_zz) = -W H - rho g A H^2 / 2, so mean(sigma_zz) =
  // -(W / A + rho g H / 2), however the ore lies. The liner's tetrahedra
  // have equal volumes: the mean is the plain mean of solids.csv.
  const TempDir dir("solid_demo");
  write_file(dir / "liner.toml", test_scenarios::shortened_liner_demo(""));
  const Result r = gfem(dir, "run liner.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const int spheres = static_cast<int>(lines_of(read_file(dir / "out" / "particles.csv")).size()) - 1;
  REQUIRE(spheres > 100);
  const double weight = spheres * kOreDensity * 4.0 / 3.0 * M_PI * std::pow(kOreRadius, 3) * kG;  // N
  const auto rows = lines_of(read_file(dir / "out" / "solids.csv"));
  REQUIRE(rows.at(0).find("element,cx,cy,cz,sxx_pa,syy_pa,szz_pa,") == 0);
  REQUIRE(rows.size() == 1 + 96);  // 4 x 4 x 1 cells of 6
  double sum = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) sum += fields_of(rows[k]).at(6);
  const double mean_szz = sum / static_cast<double>(rows.size() - 1);
  const double own = kLinerDensity * kG * kLinerHeight / 2.0;  // Pa
  const double ore = weight / kLinerArea;                       // Pa
  CAPTURE(spheres, mean_szz, own, ore);
  // The ore's part alone, within 2 % of W / A (the liner's own part is about 2.5 W / A).
  CHECK(-mean_szz - own == Approx(ore).epsilon(0.02));
}
