// `flexarm report --quick` as a user runs it, in its own process: every figure the manifest names
// is a valid PNG and SVG, the page links every figure and data file, the tabulated single-element
// frequencies equal the model library's, and the modes read off the simulated rig's spectra agree
// with the model library's frequencies to the spectral resolution.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "model/flexible_arm.hpp"
#include "tests/support/child_process.hpp"
#include "tools/report/csv_table.hpp"
#include "tools/report/rig_spectra.hpp"

namespace flexarm::report {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One run of the report serves every check (it takes about 20 s).
struct QuickReport {
  fs::path folder;
  fs::path out() const { return folder / "report"; }
  std::vector<std::string> figureIds() const {
    const std::string manifest = contents(out() / "figures.json");
    std::vector<std::string> ids;
    const std::regex id("\\{\"id\":\"([a-z0-9_]+)\"");
    for (auto it = std::sregex_iterator(manifest.begin(), manifest.end(), id); it != std::sregex_iterator(); ++it)
      ids.push_back((*it)[1]);
    return ids;
  }
  void everyFigureIsAValidPngAndSvg() const;
  void thePageLinksEveryFigureAndEveryDataFile() const;
  void theSingleElementFrequenciesAreTheModelLibrarys() const;
  void theRigSpectraShowTheModelsModesToTheirResolution() const;
};

TEST(FlexarmReport, QuickRunDrawsEveryFigureLinksItAndAgreesWithTheModelLibrary) {
  QuickReport report{fs::temp_directory_path() / ("flexarm_report_test_" + std::to_string(::getpid()))};
  fs::remove_all(report.folder);
  fs::create_directories(report.folder / "logs");
  testing::ChildProcess child({FLEXARM_EXECUTABLE, "report", "--quick", "--out", report.out().string(), "--scenarios",
                               FLEXARM_SCENARIO_DIR, "-j", "2"},
                              report.folder / "logs");
  const testing::ProcessResult result = child.wait();
  ASSERT_EQ(result.exitStatus, 0) << result.standardError;
  EXPECT_NE(result.standardOutput.find("wrote " + (report.out() / "index.html").string()), std::string::npos);
  {
    SCOPED_TRACE("figures");
    report.everyFigureIsAValidPngAndSvg();
  }
  {
    SCOPED_TRACE("page");
    report.thePageLinksEveryFigureAndEveryDataFile();
  }
  {
    SCOPED_TRACE("frequency table");
    report.theSingleElementFrequenciesAreTheModelLibrarys();
  }
  {
    SCOPED_TRACE("rig spectra");
    report.theRigSpectraShowTheModelsModesToTheirResolution();
  }
  fs::remove_all(report.folder);
}

void QuickReport::everyFigureIsAValidPngAndSvg() const {
  const std::vector<std::string> ids = figureIds();
  ASSERT_GE(ids.size(), 12u);
  for (const std::string& id : ids) {
    const std::string png = contents(out() / "figures" / (id + ".png"));
    ASSERT_GT(png.size(), 24u) << id;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << id;
    EXPECT_EQ(png.substr(12, 4), "IHDR") << id;
    const auto be32 = [&png](std::size_t at) {
      return (unsigned(static_cast<unsigned char>(png[at])) << 24) | (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
             (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
    };
    EXPECT_GT(be32(16), 300u) << id << ": width";
    EXPECT_GT(be32(20), 200u) << id << ": height";
    EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND") << id;
    const fs::path svg = out() / "figures" / (id + ".svg");
    xmlDocPtr doc = xmlReadFile(svg.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOWARNING | XML_PARSE_NOERROR);
    ASSERT_NE(doc, nullptr) << svg << " is not well-formed XML";
    const xmlNode* root = xmlDocGetRootElement(doc);
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg") << id;
    ASSERT_NE(root->ns, nullptr);
    EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.w3.org/2000/svg") << id;
    xmlFreeDoc(doc);
  }
}

void QuickReport::thePageLinksEveryFigureAndEveryDataFile() const {
  const std::string page = contents(out() / "index.html");
  for (const std::string& id : figureIds()) {
    EXPECT_NE(page.find("<img src=\"figures/" + id + ".png\""), std::string::npos) << id;
    EXPECT_NE(page.find("<a href=\"figures/" + id + ".svg\""), std::string::npos) << id;
  }
  const std::regex data("href=\"data/([^\"]+)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), data); it != std::sregex_iterator(); ++it, ++links)
    EXPECT_TRUE(fs::exists(out() / "data" / (*it)[1].str())) << (*it)[1];
  EXPECT_GE(links, 12);
  // Every figure names the seed figure it stands for or says what it shows, and how to regenerate it.
  EXPECT_NE(page.find("seed 000 figure 2"), std::string::npos);
  EXPECT_NE(page.find("seed 000 figure 13"), std::string::npos);
  EXPECT_NE(page.find("flexarm sweep "), std::string::npos);
  EXPECT_NE(page.find("flexarm run "), std::string::npos);
  // The two-link section: seed 002's figures 4 and 5, the fit and the seed's numbers beside the model's.
  EXPECT_NE(page.find("seed 002 figure 4"), std::string::npos);
  EXPECT_NE(page.find("seed 002 figure 5"), std::string::npos);
  EXPECT_NE(page.find("flexarm-model --two-link-seed"), std::string::npos);
  // ... and why the seed's controllers show no effect there: eq 62 read literally, the joint servo.
  EXPECT_NE(page.find("seed 002 eq 62"), std::string::npos);
  for (const char* figure : {"two_link_eq62", "two_link_joint_servo"})
    EXPECT_NE(page.find(std::string("figures/") + figure + ".png"), std::string::npos) << figure;
  for (const char* table : {"two_link_seed_fit", "two_link_seed_numbers", "two_link_seed_claims"})
    EXPECT_NE(page.find(std::string("<h3 id=\"") + table + "\">"), std::string::npos) << table;
}

void QuickReport::theSingleElementFrequenciesAreTheModelLibrarys() const {
  const std::string page = contents(out() / "index.html");
  const std::size_t table = page.find("<h3 id=\"frequency_table\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = page.substr(table, page.find("</table>", table) - table);
  // Rows: payload (g), mode, one element (Hz), ...
  const std::regex row("<tr><td>([0-9.]+)</td><td>([123])</td><td>([^<]+)</td>");
  int checked = 0;
  for (auto it = std::sregex_iterator(rows.begin(), rows.end(), row); it != std::sregex_iterator(); ++it) {
    const double payload = std::stod((*it)[1]) * 1e-3;
    const int mode = std::stoi((*it)[2]);
    model::ArmParameters p;
    p.payloadMass = payload;
    p.elementCount = 1;
    const Eigen::VectorXd f = model::FlexibleArm(p).flexibleFrequenciesHz();
    if (mode > f.size()) {
      EXPECT_EQ((*it)[3], "-");
      continue;
    }
    // Printed to 4 significant digits.
    const double printed = std::stod((*it)[3]);
    EXPECT_NEAR(printed, f(mode - 1), 0.5e-3 * f(mode - 1)) << payload << " kg, mode " << mode;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // The data behind it, to the last digit.
  const CsvTable data = readCsv(out() / "data" / "frequencies_vs_payload.csv");
  const std::vector<double> n = data.numbers("plant.elementCount"), m = data.numbers("plant.payloadMass"),
                            f1 = data.numbers("f1"), f2 = data.numbers("f2");
  int rowsChecked = 0;
  for (std::size_t r = 0; r < n.size(); ++r) {
    if (n[r] != 1) continue;
    model::ArmParameters p;
    p.payloadMass = m[r];
    p.elementCount = 1;
    const Eigen::VectorXd f = model::FlexibleArm(p).flexibleFrequenciesHz();
    EXPECT_NEAR(f1[r], f(0), 1e-12 * f(0));
    EXPECT_NEAR(f2[r], f(1), 1e-12 * f(1));
    ++rowsChecked;
  }
  EXPECT_GE(rowsChecked, 6);
}

void QuickReport::theRigSpectraShowTheModelsModesToTheirResolution() const {
  const RigSpectraSettings settings = rigSpectraSettings(true);
  for (const double payload : {0.0, 0.02, 0.06}) {
    model::ArmParameters p;
    p.payloadMass = payload;
    p.elementCount = 8;
    const Eigen::VectorXd f = model::FlexibleArm(p).flexibleFrequenciesHz();
    const std::string name = payload == 0.0 ? "0g" : payload == 0.02 ? "20g" : "60g";
    const RigSpectra spectra = analyseRigRun(readCsv(out() / "data" / ("rig_" + name + ".csv")), settings);
    for (std::size_t s = 0; s < 3; ++s) {
      for (int k = 0; k < 3; ++k) {
        // Without payload the torque's 0.3 s phases hold 4.0 periods of mode 1: it is not excited.
        if (payload == 0.0 && k == 0) continue;
        double nearest = INFINITY;
        for (const SpectralPeak& peak : spectra.peaks[s]) nearest = std::min(nearest, std::abs(peak.frequency - f(k)));
        EXPECT_LE(nearest, settings.resolution()) << name << ", " << kRigSignals[s] << ", mode " << k + 1 << " at " << f(k);
      }
    }
  }
}

TEST(ReportCommand, RefusesAnUnknownOptionWithOneLine) {
  const fs::path logs = fs::temp_directory_path() / ("flexarm_report_cli_" + std::to_string(::getpid()));
  fs::create_directories(logs);
  testing::ChildProcess child({FLEXARM_EXECUTABLE, "report", "--fast"}, logs);
  const testing::ProcessResult r = child.wait();
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_EQ(r.standardError, "flexarm: report: unknown option '--fast' (see 'flexarm report --help')\n");
  testing::ChildProcess missing({FLEXARM_EXECUTABLE, "report", "--scenarios", logs.string()}, logs);
  const testing::ProcessResult m = missing.wait();
  EXPECT_EQ(m.exitStatus, 1);
  EXPECT_NE(m.standardError.find("no scenarios in"), std::string::npos) << m.standardError;
  fs::remove_all(logs);
}

}  // namespace
}  // namespace flexarm::report
