// The real `flexarm` program (a child process) under hostile and broken files: truncated zips, zip
// bombs (an entry inflating far beyond its declared size; an honest entry of 1.5 GiB of zeros
// compressed to 1.5 MB), descriptions and .ssd files with huge attribute values, deep nesting and
// entity bombs, .ssd files with algebraic cycles and dangling references.
//
// Each run must end with exit status 1 (no signal), nothing on stdout and exactly one line
// "flexarm: ..." on stderr saying what is wrong, and must write nothing outside its temporary
// folder: the child's TMPDIR is a private empty folder that must be empty again afterwards (the
// unpacked FMU removed), its working folder holds nothing new but the run's own CSV (when a run got
// as far as opening it), and the folder of the input files is unchanged. (The child's TMPDIR is
// private so that the check is exact while other tests use /tmp at the same time.)
#include <zlib.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "robustness_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::robustness {
namespace {

namespace fs = std::filesystem;
using flexarm::testing::ChildOptions;
using flexarm::testing::ChildProcess;
using flexarm::testing::ProcessResult;
using flexarm::testing::ZipBuilder;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// name -> size of every file below `folder` (relative names), folders as size -1.
std::map<std::string, std::intmax_t> listing(const fs::path& folder) {
  std::map<std::string, std::intmax_t> entries;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(e.path(), folder).string();
    entries[name] = e.is_regular_file() ? static_cast<std::intmax_t>(e.file_size()) : -1;
  }
  return entries;
}

class HostileFilesTest : public ::testing::Test {
 protected:
  HostileFilesTest() {
    for (const fs::path& p : {inputs(), work(), temporary(), captured()}) fs::create_directories(p);
  }

  fs::path inputs() const { return root_.path() / "inputs"; }
  fs::path work() const { return root_.path() / "work"; }
  fs::path temporary() const { return root_.path() / "tmp"; }
  fs::path captured() const { return root_.path() / "captured"; }
  fs::path input(const std::string& name) const { return inputs() / name; }

  // flexarm arguments..., in the working folder, with TMPDIR = the private temporary folder.
  ProcessResult flexarm(const std::vector<std::string>& arguments) {
    std::vector<std::string> commandLine{FLEXARM_EXECUTABLE};
    commandLine.insert(commandLine.end(), arguments.begin(), arguments.end());
    ChildOptions options;
    options.workingFolder = work();
    options.environment = {{"TMPDIR", temporary().string()}};
    return ChildProcess(commandLine, captured(), options).wait();
  }

  // The run must fail cleanly, saying `expected`, and leave nothing behind but `allowedOutput` in
  // the working folder.
  void expectCleanRefusal(const std::vector<std::string>& arguments, const std::string& expected,
                          const std::string& allowedOutput = "") {
    SCOPED_TRACE("flexarm " + arguments.front() + " " + arguments.back());
    const auto inputsBefore = listing(inputs());
    const ProcessResult r = flexarm(arguments);
    EXPECT_EQ(r.signal, 0) << "crashed: " << r.standardError;
    EXPECT_EQ(r.exitStatus, 1) << r.standardError;
    EXPECT_EQ(r.standardOutput, "");
    const std::string& e = r.standardError;
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e.rfind("flexarm: ", 0), 0u) << e;
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << "not exactly one line:\n" << e.substr(0, 2000);
    EXPECT_NE(e.find(expected), std::string::npos) << e.substr(0, 2000);
    EXPECT_LT(e.size(), 2000u) << "the line should say what is wrong, not repeat the input";
    EXPECT_TRUE(listing(temporary()).empty()) << "the temporary folder was not removed";
    auto produced = listing(work());
    if (!allowedOutput.empty()) produced.erase(allowedOutput);
    EXPECT_TRUE(produced.empty()) << "wrote " << produced.begin()->first << " into the working folder";
    EXPECT_EQ(listing(inputs()), inputsBefore) << "changed the folder of its inputs";
    for (const auto& entry : listing(work())) fs::remove(work() / entry.first);
  }

  // An .ssd of one component `c` whose FMU is `fmu`.
  fs::path systemOf(const fs::path& fmu, const std::string& name = "one.ssd") {
    const std::string text =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\""
        " version=\"1.0\" name=\"one\"><ssd:System name=\"one\"><ssd:Elements>"
        "<ssd:Component name=\"c\" source=\"" + fmu.string() + "\"/>"
        "</ssd:Elements></ssd:System>"
        "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.01\"/></ssd:SystemStructureDescription>\n";
    writeText(input(name), text);
    return input(name);
  }

  fs::path fmuWithDescription(const std::string& name, const std::string& description) {
    ZipBuilder(input(name)).addFile("modelDescription.xml", description).close();
    return input(name);
  }

  // Both ways into an FMU file: `flexarm info` and `flexarm run` of a system using it.
  void expectFmuRefused(const fs::path& fmu, const std::string& expected) {
    expectCleanRefusal({"info", fmu.string()}, expected);
    expectCleanRefusal({"run", systemOf(fmu).string()}, expected);
  }

  importer::TemporaryFolder root_{"flexarm-hostile-files-test-"};
};

void writeU16(std::string& s, unsigned v) {
  s.push_back(static_cast<char>(v & 0xff));
  s.push_back(static_cast<char>((v >> 8) & 0xff));
}
void writeU32(std::string& s, std::uint32_t v) {
  writeU16(s, v & 0xffff);
  writeU16(s, v >> 16);
}

// A zip with one entry `name` of `megabytes` MiB of zeros, honestly declared, deflated by hand:
// one 1 MiB block (full flush, so it refers only to itself) repeated, then an empty final block.
// 1.5 GiB compress to about 1.5 MB and the file is written in a fraction of a second.
void writeZerosZip(const fs::path& file, const std::string& name, std::uint32_t megabytes) {
  const std::vector<unsigned char> zeros(1u << 20, 0);
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("deflateInit2");
  std::vector<unsigned char> block(1u << 16);
  z.next_in = const_cast<unsigned char*>(zeros.data());
  z.avail_in = static_cast<uInt>(zeros.size());
  z.next_out = block.data();
  z.avail_out = static_cast<uInt>(block.size());
  if (deflate(&z, Z_FULL_FLUSH) != Z_OK || z.avail_in != 0) throw std::runtime_error("deflate");
  const std::size_t produced = block.size() - z.avail_out;
  deflateEnd(&z);
  std::string data;
  for (std::uint32_t i = 0; i < megabytes; ++i) data.append(reinterpret_cast<const char*>(block.data()), produced);
  data.push_back('\x03');  // final fixed-Huffman block holding only end-of-block
  data.push_back('\x00');
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::uint32_t i = 0; i < megabytes; ++i) crc = crc32(crc, zeros.data(), static_cast<uInt>(zeros.size()));
  const std::uint32_t size = megabytes << 20;
  auto header = [&](bool central) {
    std::string h;
    writeU32(h, central ? 0x02014b50u : 0x04034b50u);
    if (central) writeU16(h, 20);
    writeU16(h, 20);  // version needed
    writeU16(h, 0);   // flags
    writeU16(h, 8);   // deflate
    writeU16(h, 0);   // time
    writeU16(h, 0x21);  // date: 1980-01-01
    writeU32(h, static_cast<std::uint32_t>(crc));
    writeU32(h, static_cast<std::uint32_t>(data.size()));
    writeU32(h, size);
    writeU16(h, static_cast<unsigned>(name.size()));
    writeU16(h, 0);  // extra
    if (central) {
      writeU16(h, 0);  // comment
      writeU16(h, 0);  // disk
      writeU16(h, 0);  // internal attributes
      writeU32(h, 0);  // external attributes
      writeU32(h, 0);  // offset of the local header
    }
    return h + name;
  };
  const std::string local = header(false), central = header(true);
  std::string end;
  writeU32(end, 0x06054b50u);
  writeU16(end, 0);
  writeU16(end, 0);
  writeU16(end, 1);
  writeU16(end, 1);
  writeU32(end, static_cast<std::uint32_t>(central.size()));
  writeU32(end, static_cast<std::uint32_t>(local.size() + data.size()));
  writeU16(end, 0);
  std::ofstream out(file, std::ios::binary);
  out << local << data << central << end;
}

TEST_F(HostileFilesTest, TruncatedFmusAreRefusedInOneLine) {
  const std::string whole = readText(projectFmuFile("FlexibleArm"));
  ASSERT_GT(whole.size(), 1000u);
  for (std::size_t keep : {whole.size() - 1, whole.size() / 2, std::size_t{100}, std::size_t{4}, std::size_t{0}}) {
    const fs::path fmu = input("truncated" + std::to_string(keep) + ".fmu");
    writeText(fmu, whole.substr(0, keep));
    expectFmuRefused(fmu, fmu.filename().string());
  }
}

TEST_F(HostileFilesTest, AnEntryInflatingFarBeyondItsDeclaredSizeIsRefused) {
  const fs::path fmu = input("bomb.fmu");
  ZipBuilder(fmu).addFile("modelDescription.xml", std::string(64u << 20, ' ')).close();  // 64 MiB -> 64 kB
  flexarm::testing::patchFirstEntryDeclaredSize(fmu, 1000);
  ASSERT_LT(fs::file_size(fmu), 1u << 20);
  expectFmuRefused(fmu, "bomb.fmu");
}

TEST_F(HostileFilesTest, AnHonestEntryOfOneAndAHalfGibibytesOfZerosIsRefusedBeforeInflating) {
  const fs::path fmu = input("zeros.fmu");
  writeZerosZip(fmu, "modelDescription.xml", 1536);
  ASSERT_LT(fs::file_size(fmu), 4u << 20);
  expectFmuRefused(fmu, "uncompressed bytes");
}

TEST_F(HostileFilesTest, TheHandMadeZipOfZerosIsAValidArchive) {
  // The bomb above is refused for its size, not for being malformed: a small one extracts.
  const fs::path fmu = input("small_zeros.fmu");
  writeZerosZip(fmu, "modelDescription.xml", 2);
  expectFmuRefused(fmu, "line 1");  // two MiB of NUL bytes are not XML: a parse error, after extraction
}

TEST_F(HostileFilesTest, DescriptionsWithHugeAttributesDeepNestingOrEntitiesAreRefused) {
  const std::string head = "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" guid=\"{x}\" modelName=\"";
  expectFmuRefused(fmuWithDescription("huge_attribute.fmu", head + std::string(2u << 20, 'n') + "\"/>"),
                   "huge_attribute.fmu");
  std::string deep = head + "m\">";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  for (int i = 0; i < 100000; ++i) deep += "</a>";
  deep += "</fmiModelDescription>";
  expectFmuRefused(fmuWithDescription("deep.fmu", deep), "deep.fmu");
  std::string laughs = "<?xml version=\"1.0\"?><!DOCTYPE fmiModelDescription [<!ENTITY a \"aaaaaaaaaa\">";
  for (int i = 1; i < 10; ++i) {
    laughs += "<!ENTITY " + std::string(1, static_cast<char>('a' + i)) + " \"";
    for (int k = 0; k < 10; ++k) laughs += "&" + std::string(1, static_cast<char>('a' + i - 1)) + ";";
    laughs += "\">";
  }
  laughs += "]><fmiModelDescription fmiVersion=\"2.0\" guid=\"{x}\" modelName=\"&j;\"/>";
  expectFmuRefused(fmuWithDescription("laughs.fmu", laughs), "laughs.fmu");
}

class HostileSystemsTest : public HostileFilesTest {
 protected:
  // A system of the project's plant and rig with the given extra component attribute text,
  // elements and connections.
  fs::path system(const std::string& name, const std::string& components, const std::string& connections) {
    const std::string text =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\""
        " version=\"1.0\" name=\"s\"><ssd:System name=\"s\"><ssd:Elements>" +
        components + "</ssd:Elements><ssd:Connections>" + connections +
        "</ssd:Connections></ssd:System>"
        "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.01\"/></ssd:SystemStructureDescription>\n";
    writeText(input(name), text);
    return input(name);
  }
  static std::string plant(const std::string& connectors) {
    return "<ssd:Component name=\"plant\" source=\"" + projectFmuFile("FlexibleArm").string() +
           "\"><ssd:Connectors>" + connectors + "</ssd:Connectors></ssd:Component>";
  }
  static std::string connector(const std::string& name, const std::string& kind) {
    return "<ssd:Connector name=\"" + name + "\" kind=\"" + kind + "\"/>";
  }
  static std::string connection(const std::string& a, const std::string& y, const std::string& b,
                                const std::string& u, const std::string& attributes = "") {
    return "<ssd:Connection startElement=\"" + a + "\" startConnector=\"" + y + "\" endElement=\"" + b +
           "\" endConnector=\"" + u + "\"" + attributes + "/>";
  }
};

TEST_F(HostileSystemsTest, AnAlgebraicCycleIsOneLineWithoutLoopSolvingAndSolvedExactlyWithIt) {
  // The plant's end-point acceleration depends directly on its torque: feeding it back is an
  // algebraic loop. Refused in one line when loop solving is off; with it, the arm at rest has the
  // exact fixed point torque = 0 (a = g tau has only tau = 0 for any gain g != 1), which the
  // iteration finds at once, so the run completes and its summary names the loop. An
  // acceleration (m/s2) into a torque (N.m) has no unit conversion: the connection says so
  // (SSP 1.0 section 5.3.2), else the loader refuses the units as incompatible.
  const fs::path loop = system("loop.ssd",
                               plant(connector("tipAcceleration", "output") + connector("torque", "input")),
                               connection("plant", "tipAcceleration", "plant", "torque",
                                          " suppressUnitConversion=\"true\""));
  expectCleanRefusal({"run", loop.string(), "--no-loop-solving"}, "algebraic loop", "loop.csv");
  const ProcessResult solved = flexarm({"run", loop.string()});
  EXPECT_EQ(solved.exitStatus, 0) << solved.standardError;
  EXPECT_NE(solved.standardOutput.find("1 algebraic loop(s)"), std::string::npos) << solved.standardOutput;
  EXPECT_NE(solved.standardOutput.find("largest residual 0\n"), std::string::npos) << solved.standardOutput;
  EXPECT_TRUE(listing(temporary()).empty()) << "the temporary folder was not removed";
}

TEST_F(HostileSystemsTest, DanglingReferencesAreOneLineNamingThem) {
  const std::string both = connector("torque", "input") + connector("hubAngle", "output");
  expectCleanRefusal({"run", system("unknown_component.ssd", plant(both),
                                    connection("plant", "hubAngle", "ghost", "u")).string()},
                     "ghost");
  expectCleanRefusal({"run", system("unknown_connector.ssd", plant(both),
                                    connection("plant", "noSuchPort", "plant", "torque")).string()},
                     "noSuchPort");
  expectCleanRefusal({"run", system("unknown_variable.ssd", plant(connector("noSuchVariable", "input")), "").string()},
                     "noSuchVariable");
  expectCleanRefusal(
      {"run", system("missing_fmu.ssd", "<ssd:Component name=\"c\" source=\"absent.fmu\"/>", "").string()},
      "absent.fmu");
  // Two connections into one input.
  expectCleanRefusal({"run", system("fed_twice.ssd",
                                    plant(both + connector("hubVelocity", "output")),
                                    connection("plant", "hubAngle", "plant", "torque") +
                                        connection("plant", "hubVelocity", "plant", "torque"))
                                 .string()},
                     "torque");
}

TEST_F(HostileSystemsTest, SystemsWithHugeAttributesOrDeepNestingAreRefused) {
  expectCleanRefusal({"run", system("huge.ssd", plant(connector(std::string(1u << 20, 'p'), "input")), "").string()},
                     "huge.ssd");
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<ssd:Elements>";
  for (int i = 0; i < 100000; ++i) deep += "</ssd:Elements>";
  expectCleanRefusal({"run", system("deep.ssd", deep, "").string()}, "deep.ssd");
  writeText(input("not_xml.ssd"), std::string(1000, '\0'));
  expectCleanRefusal({"run", input("not_xml.ssd").string()}, "not_xml.ssd");
}

// SSP packages (.ssp) and parameter sets (.ssv): the archive guards of FMUs, sources that would
// leave the package, and the hardened reader's limits on .ssv files.
class HostilePackagesTest : public HostileFilesTest {
 protected:
  using Entries = std::vector<std::pair<std::string, std::string>>;
  fs::path package(const std::string& name, const Entries& entries) {
    ZipBuilder zip(input(name));
    for (const auto& [entry, contents] : entries) zip.addFile(entry, contents);
    zip.close();
    return input(name);
  }
  // A system of the plant from `source`, bound to the parameter set `setSource` when one is given.
  static std::string systemText(const std::string& source, const std::string& setSource = "") {
    const std::string binding = setSource.empty() ? "" : "<ssd:ParameterBindings><ssd:ParameterBinding source=\"" +
                                                             setSource + "\"/></ssd:ParameterBindings>";
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\""
           " version=\"1.0\" name=\"p\"><ssd:System name=\"p\"><ssd:Elements>"
           "<ssd:Component name=\"plant\" source=\"" + source + "\">" + binding + "</ssd:Component>"
           "</ssd:Elements></ssd:System>"
           "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.01\"/></ssd:SystemStructureDescription>\n";
  }
  static std::string plantFmu() { return readText(projectFmuFile("FlexibleArm")); }
  static std::string parameterSet(const std::string& doctype, const std::string& parameters) {
    return "<?xml version=\"1.0\"?>\n" + doctype +
           "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\""
           " name=\"s\"><ssv:Parameters>" + parameters + "</ssv:Parameters></ssv:ParameterSet>\n";
  }
  // Ten levels of ten: one reference to &j; is 10^10 bytes once expanded.
  static std::string billionLaughs() {
    std::string doctype = "<!DOCTYPE ssv:ParameterSet [<!ENTITY a \"aaaaaaaaaa\">";
    for (char c = 'b'; c <= 'j'; ++c) {
      doctype += std::string("<!ENTITY ") + c + " \"";
      for (int k = 0; k < 10; ++k) doctype += std::string("&") + static_cast<char>(c - 1) + ";";
      doctype += "\">";
    }
    return parameterSet(doctype + "]>\n",
                        "<ssv:Parameter name=\"plant.payloadMass\"><ssv:String value=\"&j;\"/></ssv:Parameter>");
  }
};

TEST_F(HostilePackagesTest, AFileThatIsNotAZipIsOneLine) {
  writeText(input("text.ssp"), systemText("resources/FlexibleArm.fmu"));
  expectCleanRefusal({"run", input("text.ssp").string()}, "'" + input("text.ssp").string() + "': is not a zip archive");
  writeText(input("empty.ssp"), "");
  expectCleanRefusal({"run", input("empty.ssp").string()}, "empty.ssp");
}

TEST_F(HostilePackagesTest, AZipWithoutSystemStructureSsdIsOneLine) {
  const fs::path ssp = package("variant_only.ssp", {{"Variant.ssd", systemText("resources/FlexibleArm.fmu")},
                                                    {"resources/FlexibleArm.fmu", plantFmu()}});
  expectCleanRefusal({"run", ssp.string()}, "has no SystemStructure.ssd at its top level");
}

TEST_F(HostilePackagesTest, EntriesEscapingTheFolderAreRefusedBeforeAnythingIsWritten) {
  // The extraction folder is inside the private TMPDIR: '../x' would land in it, and the check
  // that it is empty afterwards would see it.
  expectCleanRefusal({"run", package("climb.ssp", {{"SystemStructure.ssd", systemText("resources/FlexibleArm.fmu")},
                                                   {"resources/FlexibleArm.fmu", plantFmu()},
                                                   {"../x", "outside"}})
                                 .string()},
                     "entry '../x'");
  expectCleanRefusal({"run", package("absolute.ssp", {{"SystemStructure.ssd", systemText("resources/FlexibleArm.fmu")},
                                                      {"/tmp/flexarm-absolute-entry", "outside"}})
                                 .string()},
                     "is an absolute path");
  EXPECT_FALSE(fs::exists("/tmp/flexarm-absolute-entry"));
}

TEST_F(HostilePackagesTest, SourcesPointingOutsideThePackageAreOneLine) {
  writeText(input("outside.fmu"), plantFmu());
  for (const std::string& source : {std::string("../outside.fmu"), std::string("resources/../../outside.fmu"),
                                    projectFmuFile("FlexibleArm").string(),
                                    "file://" + projectFmuFile("FlexibleArm").string()}) {
    const fs::path ssp = package("escape.ssp", {{"SystemStructure.ssd", systemText(source)},
                                                {"resources/FlexibleArm.fmu", plantFmu()}});
    expectCleanRefusal({"run", ssp.string()}, "has source '" + source + "', which lies outside the SSP package");
  }
  writeText(input("outside.ssv"), parameterSet("", ""));
  const fs::path ssp = package("escape_set.ssp", {{"SystemStructure.ssd", systemText("resources/FlexibleArm.fmu", "../outside.ssv")},
                                                  {"resources/FlexibleArm.fmu", plantFmu()}});
  expectCleanRefusal({"run", ssp.string()}, "ssd:ParameterBinding has source '../outside.ssv', which lies outside");
}

TEST_F(HostilePackagesTest, HugeAndEntityBombParameterSetsAreRefusedInAndOutsideAPackage) {
  const std::string huge = parameterSet("<!--" + std::string(17u << 20, ' ') + "-->", "");  // past the 16 MiB limit
  const Entries plantAndSystem{{"SystemStructure.ssd", systemText("resources/FlexibleArm.fmu", "resources/set.ssv")},
                               {"resources/FlexibleArm.fmu", plantFmu()}};
  Entries withHuge = plantAndSystem;
  withHuge.emplace_back("resources/set.ssv", huge);
  // Deflated to almost nothing: the package is hardly larger than the same one without the set
  // (the plant FMU is 1.9 MB deflated with the cross-built win64 and ARM binaries, FLEXARM_CROSS).
  const std::uintmax_t withoutSet = fs::file_size(package("plain.ssp", plantAndSystem));
  ASSERT_LT(fs::file_size(package("huge_set.ssp", withHuge)), withoutSet + (1u << 20));
  expectCleanRefusal({"run", input("huge_set.ssp").string()}, "is larger than the limit of 16777216 bytes");
  Entries withBomb = plantAndSystem;
  withBomb.emplace_back("resources/set.ssv", billionLaughs());
  expectCleanRefusal({"run", package("laughs_set.ssp", withBomb).string()}, "DOCTYPE");

  // The same files given with --parameters to a plain .ssd of the plant.
  writeText(input("plant.ssd"), systemText(projectFmuFile("FlexibleArm").string()));
  writeText(input("huge.ssv"), huge);
  writeText(input("laughs.ssv"), billionLaughs());
  expectCleanRefusal({"run", input("plant.ssd").string(), "--parameters", input("huge.ssv").string()},
                     "huge.ssv: is larger than the limit");
  expectCleanRefusal({"run", input("plant.ssd").string(), "--parameters", input("laughs.ssv").string()},
                     "laughs.ssv: line 2: has a DOCTYPE declaration");
}

}  // namespace
}  // namespace flexarm::robustness
