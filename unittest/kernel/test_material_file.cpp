// Material-file parser: a valid two-material file, and every error with the file name and the
// line it belongs to. Each error case edits one line of the valid file, so its line number is
// the index it edits.
#include "kernel/material/material_file.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using mps::MaterialFileError;
using mps::parse_material_file;

namespace {

const std::string file = "potentials/test_Cu_Ti.mps";

// The valid file, one string per line (line n is lines[n - 1]).
std::vector<std::string> valid_lines()
{
  return {
      "# DATE: 2025-02-04 UNITS: si CONTRIBUTOR: unit test",    //  1
      "# copper and titanium",                                  //  2
      "material Cu_OFHC",                                       //  3
      "  density               8960      # kg/m^3",             //  4
      "  youngs_modulus        124e9     # Pa",                 //  5
      "  poisson_ratio         0.34",                           //  6
      "  specific_heat         383",                            //  7
      "  melting_temperature   1356",                           //  8
      "  reference_temperature 293",                            //  9
      "  tensile_strength      220e6",                          // 10
      "  taylor_quinney        0.85",                           // 11
      "  curve                 6.05e-4 75e6",                   // 12
      "  curve                 0.05    250e6",                  // 13
      "  curve                 0.3     300e6",                  // 14
      "  johnson_cook          90e6 292e6 0.31 0.025 1.09 1.0", // 15
      "end",                                                    // 16
      "",                                                       // 17
      "material CP_Ti",                                         // 18
      "  density        4510",                                  // 19
      "  youngs_modulus 105e9",                                 // 20
      "  poisson_ratio  0.34",                                  // 21
      "end",                                                    // 22
  };
}

std::string join(const std::vector<std::string> &lines, const std::string &eol = "\n")
{
  std::string s;
  for (const auto &l : lines) s += l + eol;
  return s;
}

// Expects parse to throw a MaterialFileError for `line`, whose what() starts with
// "file:line:" and mentions `fragment`.
void expect_error(const std::string &text, int line, const std::string &fragment,
                  const std::string &units = "si")
{
  try {
    parse_material_file(text, file, units);
    ADD_FAILURE() << "no error; expected one on line " << line << " about '" << fragment << "'";
  } catch (const MaterialFileError &e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(what.rfind(file + ":" + std::to_string(line) + ":", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  } catch (const std::exception &e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

// The valid file with line n (1-based) replaced.
std::string with_line(int n, const std::string &replacement)
{
  auto lines = valid_lines();
  lines.at(n - 1) = replacement;
  return join(lines);
}

} // namespace

TEST(MaterialFile, ValidFileParsesWithAllValues)
{
  const auto m = parse_material_file(join(valid_lines()), file);
  ASSERT_EQ(m.size(), 2u);

  const auto &cu = m[0];
  EXPECT_EQ(cu.name, "Cu_OFHC");
  EXPECT_EQ(cu.line, 3);
  EXPECT_EQ(cu.density, 8960);
  EXPECT_EQ(cu.youngs, 124e9);
  EXPECT_EQ(cu.poisson, 0.34);
  EXPECT_EQ(cu.specific_heat, 383);
  EXPECT_EQ(cu.melting_temperature, 1356);
  EXPECT_EQ(cu.reference_temperature, 293);
  EXPECT_EQ(cu.tensile_strength, 220e6);
  EXPECT_EQ(cu.taylor_quinney, 0.85);
  const auto &curve = cu.data<mps::CurveHardening>().points;
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[0].strain, 6.05e-4);
  EXPECT_EQ(curve[0].stress, 75e6);
  EXPECT_EQ(curve[1].strain, 0.05);
  EXPECT_EQ(curve[1].stress, 250e6);
  EXPECT_EQ(curve[2].strain, 0.3);
  EXPECT_EQ(curve[2].stress, 300e6);
  ASSERT_TRUE(cu.data<mps::JohnsonCookHardening>().given());
  const auto &jc = cu.data<mps::JohnsonCookHardening>().p;
  EXPECT_EQ(jc.A, 90e6);
  EXPECT_EQ(jc.B, 292e6);
  EXPECT_EQ(jc.n, 0.31);
  EXPECT_EQ(jc.C, 0.025);
  EXPECT_EQ(jc.m, 1.09);
  EXPECT_EQ(jc.rate0, 1.0);

  const auto &ti = m[1];
  EXPECT_EQ(ti.name, "CP_Ti");
  EXPECT_EQ(ti.line, 18);
  EXPECT_EQ(ti.density, 4510);
  EXPECT_EQ(ti.youngs, 105e9);
  EXPECT_EQ(ti.poisson, 0.34);
  // defaults for what the block leaves out
  EXPECT_EQ(ti.specific_heat, 0);
  EXPECT_EQ(ti.reference_temperature, 298.0);
  EXPECT_EQ(ti.taylor_quinney, 0.9);
  EXPECT_TRUE(ti.data<mps::CurveHardening>().points.empty());
  EXPECT_FALSE(ti.data<mps::JohnsonCookHardening>().given());
  EXPECT_TRUE(mps::Hardening::given(ti.hardening_data).empty());
}

// The narrowest statement of the name bug: a material name is a word, not a number.
TEST(MaterialFile, MaterialNameIsNotParsedAsANumber)
{
  const std::string text = "material Cu\n density 8960\n youngs_modulus 124e9\n"
                           " poisson_ratio 0.34\nend\n";
  std::vector<mps::Material> m;
  try {
    m = parse_material_file(text, file);
  } catch (const MaterialFileError &e) {
    FAIL() << e.what();
  }
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].name, "Cu");
}

TEST(MaterialFile, WindowsLineEndingsParse)
{
  const auto m = parse_material_file(join(valid_lines(), "\r\n"), file);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].poisson, 0.34);
}

TEST(MaterialFile, MatchingUnitsTagOtherThanSi)
{
  const auto m = parse_material_file(with_line(1, "# UNITS: metal"), file, "metal");
  EXPECT_EQ(m.size(), 2u);
}

TEST(MaterialFile, UnknownKeyword)
{
  expect_error(with_line(7, "  hardness 3"), 7, "unknown keyword 'hardness'");
}

TEST(MaterialFile, MissingValue)
{
  expect_error(with_line(4, "  density   # kg/m^3"), 4, "takes 1 value(s), found 0");
}

TEST(MaterialFile, TooManyValues)
{
  expect_error(with_line(12, "  curve 6.05e-4 75e6 3"), 12, "takes 2 value(s), found 3");
}

TEST(MaterialFile, NonNumericValue)
{
  expect_error(with_line(5, "  youngs_modulus 124GPa"), 5, "'124GPa'");
  expect_error(with_line(6, "  poisson_ratio nan"), 6, "not a number");
  expect_error(with_line(19, "  density 1e999"), 19, "not a number");
}

TEST(MaterialFile, CurveStrainNotIncreasing)
{
  expect_error(with_line(13, "  curve 6.05e-4 250e6"), 13, "strains must increase"); // equal
  expect_error(with_line(14, "  curve 0.01 300e6"), 14, "strains must increase");    // smaller
}

TEST(MaterialFile, CurveStressFalling)
{
  expect_error(with_line(14, "  curve 0.3 200e6"), 14, "stress falls");
}

TEST(MaterialFile, NonPositiveModulus)
{
  expect_error(with_line(5, "  youngs_modulus -124e9"), 5, "youngs_modulus must be positive");
  expect_error(with_line(20, "  youngs_modulus 0"), 20, "youngs_modulus must be positive");
}

TEST(MaterialFile, PoissonRatioOutsideRange)
{
  expect_error(with_line(6, "  poisson_ratio 0.5"), 6, "poisson_ratio must lie in [0, 0.5)");
  expect_error(with_line(21, "  poisson_ratio -0.1"), 21, "poisson_ratio must lie in [0, 0.5)");
  // 0 and just below 0.5 are accepted
  EXPECT_NO_THROW(parse_material_file(with_line(21, "  poisson_ratio 0"), file));
  EXPECT_NO_THROW(parse_material_file(with_line(21, "  poisson_ratio 0.4999"), file));
}

TEST(MaterialFile, WrongUnitsTagOnFirstLine)
{
  expect_error(with_line(1, "# DATE: 2025-02-04 UNITS: metal"), 1, "UNITS: metal");
  // and the other way round: an si file in a metal simulation
  expect_error(join(valid_lines()), 1, "simulation uses metal", "metal");
}

TEST(MaterialFile, TruncatedFile)
{
  auto lines = valid_lines();
  lines.resize(21); // drop the last "end"
  expect_error(join(lines), 18, "'CP_Ti' is not closed by 'end'");
  lines.resize(10); // cut in the middle of the first block
  expect_error(join(lines), 3, "'Cu_OFHC' is not closed by 'end'");
}

TEST(MaterialFile, MaterialNotClosedBeforeTheNext)
{
  expect_error(with_line(16, "material Cu_other"), 16, "not closed by 'end' before a new one");
}

TEST(MaterialFile, BinaryGarbage)
{
  const std::string garbage("  specific_heat \0\x01\x7f\xfe", 20);
  expect_error(with_line(7, garbage), 7, "binary");
}

TEST(MaterialFile, KeywordOutsideBlock)
{
  expect_error(with_line(17, "density 8960"), 17, "outside a 'material ... end' block");
  expect_error(with_line(2, "end"), 2, "outside");
}

TEST(MaterialFile, DuplicateMaterial)
{
  expect_error(with_line(18, "material Cu_OFHC"), 18, "'Cu_OFHC' defined twice");
}

TEST(MaterialFile, MissingRequiredProperty)
{
  expect_error(with_line(19, "# density forgotten"), 22, "no positive density");
  expect_error(with_line(21, ""), 22, "no poisson_ratio");
}

TEST(MaterialFile, FirstCurvePointOffTheElasticLine)
{
  // slope 75e6 / 1e-3 = 75 GPa against E = 124 GPa; reported at the material's line
  expect_error(with_line(12, "  curve 1e-3 75e6"), 3, "not on the elastic line");
  // within 1 % of E is on the line
  EXPECT_NO_THROW(parse_material_file(with_line(12, "  curve 6e-4 74.9e6"), file));
}

TEST(MaterialFile, EmptyFile)
{
  expect_error("", 1, "no material");
  expect_error("# UNITS: si\n\n# nothing here\n", 3, "no material");
}

TEST(MaterialFile, MaterialNeedsExactlyOneName)
{
  expect_error(with_line(18, "material"), 18, "'material' takes one name");
  expect_error(with_line(18, "material CP Ti"), 18, "'material' takes one name");
}

TEST(MaterialFile, EndTakesNoValue)
{
  expect_error(with_line(16, "end 1"), 16, "'end' takes no value");
}

// Melting: latent heat and viscosity of the melt are read, must not be negative, and need the
// melting temperature they belong to.
TEST(MaterialFile, MeltingKeywords)
{
  const auto m = parse_material_file(
      with_line(11, "  latent_heat_fusion 209e3\n  melt_viscosity 4.4e-3"), file);
  EXPECT_EQ(m[0].latent_heat, 209e3);
  EXPECT_EQ(m[0].melt_viscosity, 4.4e-3);
  EXPECT_EQ(m[1].latent_heat, 0.0);
  expect_error(with_line(11, "  latent_heat_fusion -1"), 11, "latent_heat_fusion must be >= 0");
  expect_error(with_line(11, "  melt_viscosity -1e-3"), 11, "melt_viscosity must be >= 0");
  expect_error(with_line(11, "  latent_heat_fusion 1 2"), 11, "takes 1 value");
  // CP_Ti (lines 18-22) has no melting temperature: the error is on its 'end' line, one further
  // down for the added line
  expect_error(with_line(21, "  poisson_ratio 0.34\n  latent_heat_fusion 296e3"), 23,
               "no melting_temperature");
}
