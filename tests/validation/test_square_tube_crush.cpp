// The square tube of examples/square_tube crushed 60 mm at 10 m/s, run through the whole path
// (deck, model, run, result files), against the theory of progressive folding:
//  - mean crush force against Abramowicz and Jones (1984), P_m = 13.06 sigma_0 h^(5/3) c^(1/3);
//  - folding, not squashing: force peaks one fold apart (the fold half-length H of Wierzbicki and
//    Abramowicz, 0.73 x 2H of crush per fold), and the tube below the folds stays straight;
//  - hourglass energy under 5 % of internal energy, energy balance within 1 % of the absorbed energy.
// It runs for minutes (label slow); the fast suite runs the example for 0.3 ms only.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"
#include "solver/simulation.hpp"

namespace {

using Table = std::vector<std::vector<std::string>>;

Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  Table rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(field);
    rows.push_back(std::move(row));
  }
  return rows;
}

struct Crush {
  solver::Model model;
  solver::RunResult result;
  std::filesystem::path folder;
};

// One run shared by the tests below: it is the expensive part.
const Crush& crush() {
  static const Crush run = [] {
    Crush c;
    keyword::Diagnostics d;
    const keyword::Deck deck = keyword::read_deck(SQUARE_TUBE_DECK, d);
    c.model = solver::build_model(deck, d);
    EXPECT_FALSE(d.has_errors());
    c.folder = std::filesystem::path(RESULTS_DIR) / "square_tube";
    std::filesystem::remove_all(c.folder);
    std::filesystem::create_directories(c.folder);
    std::ostringstream progress;
    c.result = solver::run_simulation(c.model, solver::RunOptions{c.folder.string(), true, {}, nullptr, {}, nullptr}, progress);
    return c;
  }();
  return run;
}

constexpr double side = 40.0, wall = 1.0, speed = 10.0;  // mm, mm, mm/ms

// Crush force (reaction of the driven end, N) against crush distance (mm).
std::vector<std::pair<double, double>> force_curve() {
  std::vector<std::pair<double, double>> curve;
  for (const auto& row : read_csv(crush().folder / "bndout.csv"))
    if (row.at(1) == "prescribed") curve.emplace_back(speed * std::stod(row.at(0)), -std::stod(row.at(5)));
  return curve;
}

}  // namespace

TEST(SquareTubeCrush, RunsToTheEnd) {
  EXPECT_EQ(crush().result.status, solver::RunStatus::normal) << crush().result.message;
  EXPECT_NEAR(crush().result.end_time, 6.0, 1e-3);
}

TEST(SquareTubeCrush, MeanForceMatchesAbramowiczJones) {
  // sigma_0 = (sigma_y + sigma_u) / 2 as Abramowicz and Jones took it from tensile tests: sigma_u
  // is the engineering tensile strength of the model's hardening curve, max sigma(eps) e^-eps
  // (Considere), here 350 e^-0.2 = 286.6 MPa, so sigma_0 = 268.3 MPa and P_m = 11.99 kN.
  const auto& material = std::get<solver::PiecewiseLinearMaterial>(crush().model.materials.at(0));
  double strength = 0.0;
  for (double eps = 0.0; eps < 1.0; eps += 1e-4) {
    const auto& e = material.plastic_strain;
    const auto k = static_cast<std::size_t>(std::upper_bound(e.begin() + 1, e.end() - 1, eps) - e.begin());
    const double s = material.yield_stress[k - 1] +
                     (material.yield_stress[k] - material.yield_stress[k - 1]) * (eps - e[k - 1]) / (e[k] - e[k - 1]);
    strength = std::max(strength, s * std::exp(-eps));
  }
  const double sigma0 = 0.5 * (material.yield_stress.front() + strength);
  EXPECT_NEAR(sigma0, 268.3, 0.1);
  const double abramowicz_jones = 13.06 * sigma0 * std::pow(wall, 5.0 / 3.0) * std::cbrt(side);

  // Mean force = work of the crush force / crush distance, over the whole 60 mm (as tests report).
  const auto curve = force_curve();
  ASSERT_GT(curve.size(), 500u);
  double work = 0.0;
  for (std::size_t k = 1; k < curve.size(); ++k)
    work += 0.5 * (curve[k].second + curve[k - 1].second) * (curve[k].first - curve[k - 1].first);
  const double mean = work / curve.back().first;
  // The formula fits drop tests of mild-steel tubes, symmetric mode, with a scatter of about
  // +-10 %; with 5 to 6 shells per fold half-length a shell model is expected within +-15 % of it
  // (method notes, section 6.4). The model has no strain-rate effect, so no dynamic factor.
  EXPECT_NEAR(mean / abramowicz_jones, 1.0, 0.15) << "mean " << mean << " N, Abramowicz-Jones " << abramowicz_jones << " N";
}

TEST(SquareTubeCrush, FoldsProgressivelyOneFoldAtATime) {
  // Peaks of the crush force (largest within +-5 mm of crush, after the first 5 mm, where the
  // first fold forms out of the squashed wall) are the next folds forming; their spacing is the
  // crush per fold, 0.73 x 2H with H = 0.99 h^(1/3) c^(2/3) = 11.58 mm, i.e. 16.9 mm. 60 mm of
  // crush holds three such folds after the first.
  const auto curve = force_curve();
  const double fold_half_length = 0.99 * std::cbrt(wall) * std::pow(side, 2.0 / 3.0);
  const double per_fold = 0.73 * 2.0 * fold_half_length;
  // Smooth over 1 mm so that contact chatter does not count as a peak.
  std::vector<double> smooth(curve.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t j = k >= 5 ? k - 5 : 0; j < std::min(curve.size(), k + 6); ++j) sum += curve[j].second, ++n;
    smooth[k] = sum / n;
  }
  std::vector<double> peaks;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    if (curve[k].first < 5.0 || curve[k].first > curve.back().first - 1.0) continue;  // not the rising end
    bool largest = true;
    for (std::size_t j = 0; j < curve.size() && largest; ++j)
      if (std::fabs(curve[j].first - curve[k].first) <= 5.0 && smooth[j] > smooth[k]) largest = false;
    if (largest) peaks.push_back(curve[k].first);
  }
  ASSERT_GE(peaks.size(), 3u);
  const double spacing = (peaks.back() - peaks.front()) / static_cast<double>(peaks.size() - 1);
  // The fold length varies by a few millimetres from fold to fold (mixed lobes, friction): 25 %.
  EXPECT_NEAR(spacing / per_fold, 1.0, 0.25) << "peaks at " << peaks.front() << " ... " << peaks.back() << " mm";

  // Progressive: folds start at the driven end and move down the tube one after another. The
  // history nodes sit in the middle of one wall every 10 mm; a fold has reached a node when the
  // wall there has moved a millimetre sideways. Two nodes more than one fold length (2H) apart
  // are reached in order, top first; the bottom 10 mm never are (the base stays straight).
  std::map<double, double> arrival;  // height z (mm) -> time the fold reached it (ms)
  for (const auto& row : read_csv(crush().folder / "nodout.csv")) {
    const double z0 = std::stod(row.at(4)) - std::stod(row.at(7));  // initial height
    if (std::stoll(row.at(1)) == 6001 || arrival.count(std::round(z0))) continue;
    if (std::fabs(std::stod(row.at(6))) > 1.0) arrival[std::round(z0)] = std::stod(row.at(0));
  }
  EXPECT_GE(arrival.size(), 5u);  // 60 mm of crush folds well over 50 mm of tube
  EXPECT_FALSE(arrival.count(10.0));
  for (const auto& [z_low, t_low] : arrival)
    for (const auto& [z_high, t_high] : arrival) {
      if (z_high - z_low > 2.0 * fold_half_length) {
        EXPECT_LT(t_high, t_low) << "z " << z_high << " and " << z_low;
      }
    }
}

TEST(SquareTubeCrush, HourglassAndEnergyStayInBounds) {
  const Table glstat = read_csv(crush().folder / "glstat.csv");
  ASSERT_FALSE(glstat.empty());
  const double absorbed = std::stod(glstat.back().at(3));  // internal energy at the end
  double worst_hourglass = 0.0, worst_balance = 0.0;
  for (const auto& row : glstat) {
    const double internal = std::stod(row.at(3)), hourglass = std::stod(row.at(4));
    const double total = std::stod(row.at(7)), external_work = std::stod(row.at(6));
    if (internal > 1000.0) worst_hourglass = std::max(worst_hourglass, hourglass / internal);  // past the first 1 J
    worst_balance = std::max(worst_balance, std::fabs(total - external_work));
  }
  EXPECT_LT(worst_hourglass, 0.05);  // the bound for a usable crush model
  // Total energy = external work, at every output, within 1 % of the energy absorbed by the end.
  // (The ratio itself starts about 1.4 % low: the impulsive start of the driven end costs the
  // central-difference balance about m V^2 / 2 of its nodes, 63 mJ, a fixed amount that is
  // 0.01 % of the 657 J at the end.)
  EXPECT_LT(worst_balance, 0.01 * absorbed);
  EXPECT_NEAR(std::stod(glstat.back().at(8)), 1.0, 0.01);
}
