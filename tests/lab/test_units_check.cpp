// The parameter-table unit check: the thesis's Table 6 as printed, and tables with
// planted errors.
#include "lab/units_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"

namespace fe2dem {
namespace {

TEST(UnitsCheck, ExpressionEvaluator) {
  EXPECT_DOUBLE_EQ(evaluate_expression("sqrt(1e-5)"), std::sqrt(1e-5));
  EXPECT_DOUBLE_EQ(evaluate_expression("1e-4*sqrt(1e-5)"), 1e-4 * std::sqrt(1e-5));
  EXPECT_DOUBLE_EQ(evaluate_expression("0.1/sqrt(1e-5)"), 0.1 / std::sqrt(1e-5));
  EXPECT_DOUBLE_EQ(evaluate_expression("100e5"), 1e7);
  EXPECT_THROW(evaluate_expression("sqrt(2"), Error);
  EXPECT_THROW(evaluate_expression("2 kg"), Error);
}

// Table 6 of the thesis, transcribed as printed: the dimensional gamma_n (0.3125 kg/s) is
// not 0.001 / sqrt(1e-5) = 0.3162 kg/s but follows from t_u rounded to 0.0032 s - the
// same rounding as the 312.5 of the thesis's eqs. 29 and 31. Every other row is consistent.
TEST(UnitsCheck, ThesisTable6HasOneRoundedTimeUnit) {
  const std::filesystem::path table =
      std::filesystem::path(FE2DEM_SOURCE_DIR) / "data" / "thesis" / "table6_dem_parameters.csv";
  const UnitsCheck c = check_units_table(table.string());
  EXPECT_NEAR(c.time_unit, std::sqrt(1e-5), 1e-15);
  EXPECT_GE(c.rows.size(), 15u);
  ASSERT_EQ(c.n_inconsistent, 1);
  for (const auto& r : c.rows) {
    if (r.property != "normal_viscosity") {
      EXPECT_TRUE(r.consistent) << r.property;
      continue;
    }
    EXPECT_FALSE(r.consistent);
    EXPECT_NEAR(r.converted[0], 0.001 / std::sqrt(1e-5), 1e-12);
    EXPECT_NEAR(r.worst_relative_error, 1 - 0.3125 / (0.001 / std::sqrt(1e-5)), 1e-9);
    EXPECT_NE(r.explanation.find("t_u = 0.0032 s"), std::string::npos) << r.explanation;
    EXPECT_NE(r.explanation.find("rounded to 2 significant digits"), std::string::npos) << r.explanation;
  }
}

TEST(UnitsCheck, PlantedErrorsAreFound) {
  const auto path = std::filesystem::temp_directory_path() / "fe2dem_units_check.csv";
  std::ofstream(path) << "# a table with two planted errors\n"
                         "property,symbol,dimensionless,dimensional,si_unit\n"
                         "time_unit,t_u,1,0.01,s\n"
                         "stiffness,k,5,5e4,kg/s2\n"            // right: 5 / 0.01^2
                         "viscosity,g,2,2000,kg/s\n"            // wrong: should be 200
                         "ratio,r,0.3|0.4,0.3|0.5,-\n"          // wrong second alternative
                         "speed,v,1-2,100-200,m/s\n";           // right range
  const UnitsCheck c = check_units_table(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(c.rows.size(), 4u);
  EXPECT_TRUE(c.rows[0].consistent);
  EXPECT_FALSE(c.rows[1].consistent);
  EXPECT_NE(c.rows[1].explanation.find("t_u = 0.001 s"), std::string::npos) << c.rows[1].explanation;
  EXPECT_FALSE(c.rows[2].consistent);
  EXPECT_NE(c.rows[2].explanation.find("no unit scaling"), std::string::npos) << c.rows[2].explanation;
  EXPECT_TRUE(c.rows[3].consistent);
  EXPECT_EQ(c.n_inconsistent, 2);
}

}  // namespace
}  // namespace fe2dem
