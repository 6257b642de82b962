// md_gen: the build-time generator of one FMU's modelDescription.xml and documentation/index.html,
// from the same variable table the FMU binary is compiled with (so the two cannot disagree), for
// its FMI 2.0 version (--out) and its FMI 3.0 version (--fmi3-out). It refuses to write a
// description that breaks an FMI 2.0 rule or, when the schema folder exists, the version's XSD.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "common/build_version.hpp"
#include "fmu/documentation.hpp"
#include "fmu/fmi3_definition.hpp"
#include "fmu/fmi3_documentation.hpp"
#include "fmu/fmu_definition.hpp"
#include "modelDescription/fmi3_writer.hpp"
#include "modelDescription/rules.hpp"
#include "modelDescription/writer.hpp"
#include "modelDescription/xsd_check.hpp"

namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// True when xml passes the schema (or the schema folder is absent, said on stdout).
template <class Validate>
bool passesSchema(const std::string& id, const std::string& xml, const fs::path& schema, const char* rootFile,
                  const char* version, Validate validate) {
  if (schema.empty()) return true;
  if (!fs::exists(schema / rootFile)) {
    std::cout << "md_gen: schema folder " << schema << " not found: " << version << " XSD validation skipped\n";
    return true;
  }
  const auto errors = validate(xml, schema);
  if (errors.empty()) return true;
  std::cerr << "md_gen: " << id << " fails the " << version << " XSD:\n";
  for (const auto& e : errors) std::cerr << "  " << e << "\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    fs::path out, schema, out3, schema3;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--out") out = argv[i + 1];
      else if (flag == "--schema") schema = argv[i + 1];
      else if (flag == "--fmi3-out") out3 = argv[i + 1];
      else if (flag == "--fmi3-schema") schema3 = argv[i + 1];
      else throw std::runtime_error("unknown option " + flag);
    }
    if (out.empty() && out3.empty())
      throw std::runtime_error(
          "usage: md_gen [--out DIR [--schema FMI2_XSD_DIR]] [--fmi3-out DIR [--fmi3-schema FMI3_XSD_DIR]]");
    const auto& definition = flexarm::fmu::thisFmu();
    const std::string& id = definition.modelIdentifier();
    // The files name the version and commit they were built from; the binary does not carry it,
    // and neither the GUID nor the instantiationToken hashes it (modelDescription/guid.cpp,
    // fmi3_export.cpp), so the files and the binary agree across commits.
    flexarm::md::ModelDescription description = definition.description();
    description.generationTool = std::string("flexarm ") + flexarm::buildVersion();
    const auto findings = flexarm::md::checkRules(description, {.strictUniqueValueReferences = true});
    if (!flexarm::md::passes(findings)) {
      std::cerr << "md_gen: " << id << " breaks FMI 2.0 rules:\n" << flexarm::md::formatFindings(findings);
      return 1;
    }
    if (!out.empty()) {
      const std::string xml = flexarm::md::writeModelDescriptionXml(description);
      if (!passesSchema(id, xml, schema, "fmi2ModelDescription.xsd", "FMI 2.0", flexarm::md::validateAgainstSchema))
        return 1;
      writeFile(out / "modelDescription.xml", xml);
      writeFile(out / "documentation" / "index.html", flexarm::fmu::documentationPage(definition, description));
    }
    if (!out3.empty()) {
      // The same derivation the FMI 3.0 binary makes at instantiation: the same instantiationToken.
      const flexarm::fmu::Fmi3Definition fmi3(definition);
      flexarm::md::Fmi3Export description3 = fmi3.description();
      description3.generationTool = description.generationTool;
      const std::string xml = flexarm::md::writeFmi3ModelDescriptionXml(description3);
      if (!passesSchema(id, xml, schema3, "fmi3ModelDescription.xsd", "FMI 3.0", flexarm::md::validateAgainstFmi3Schema))
        return 1;
      writeFile(out3 / "modelDescription.xml", xml);
      writeFile(out3 / "documentation" / "index.html", flexarm::fmu::fmi3DocumentationPage(fmi3, description3));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "md_gen: " << e.what() << "\n";
    return 1;
  }
}
